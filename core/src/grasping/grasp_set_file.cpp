#include "../io/object_element_reader.hpp"

#include <simox/core/atomic_file.hpp>
#include <simox/core/diagnostics.hpp>
#include <simox/core/exception.hpp>
#include <simox/grasping/grasp_set_file.hpp>
#include <simox/io/object_writer.hpp>
#include <simox/xml/xml_document.hpp>

#include <cctype>
#include <fstream>
#include <iostream>
#include <sstream>

namespace simox::grasping
{

io::GraspSpec toGraspSpec(const Grasp& grasp)
{
    io::GraspSpec spec;
    spec.name = grasp.name;
    spec.creation = grasp.creationMethod;
    spec.preshape = grasp.preshape;
    spec.quality = grasp.quality;
    spec.objectInTcp = grasp.objectInTcp;
    if (!grasp.configuration.empty())
    {
        model::ConfigurationSpec configuration;
        configuration.name = grasp.name;
        configuration.values = grasp.configuration;
        spec.configuration = configuration;
    }
    return spec;
}

io::GraspSetSpec toGraspSetSpec(const std::string& name, const std::string& robotType,
                                const std::string& endEffector, const std::vector<Grasp>& grasps)
{
    io::GraspSetSpec set;
    set.name = name;
    set.robotType = robotType;
    set.endEffector = endEffector;
    for (const Grasp& g : grasps)
        set.grasps.push_back(toGraspSpec(g));
    return set;
}

namespace
{

bool equalsIgnoringCase(std::string_view a, std::string_view b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

/// Where the root's children that are <GraspSet>s lie in the text, and the root's end tag.
struct Layout
{
    std::vector<std::pair<std::size_t, std::size_t>> graspSets; ///< [begin, end) in text order
    std::size_t rootEndTag = std::string::npos;                 ///< '<' of </Root>
    std::size_t rootSelfClosing = std::string::npos;            ///< '/' of <Root .../>
    std::size_t rootStartEnd = std::string::npos;               ///< after the root's start tag
};

/// A scan of the markup with the parser's rules (comments, CDATA, declarations skipped; an end
/// tag closes the innermost element), so it finds the elements the parser found.
Layout scan(const std::string& text, const std::string& fileName)
{
    Layout layout;
    int depth = 0;
    bool rootSeen = false;
    std::size_t openSet = std::string::npos;
    auto skipTo = [&](std::size_t from, const char* end)
    {
        const std::size_t at = text.find(end, from);
        if (at == std::string::npos)
            throw simox::Exception(fileName + ": unterminated markup");
        return at + std::char_traits<char>::length(end);
    };
    for (std::size_t i = text.find('<'); i != std::string::npos; i = text.find('<', i))
    {
        if (text.compare(i, 4, "<!--") == 0)
        {
            i = skipTo(i + 4, "-->");
            continue;
        }
        if (text.compare(i, 9, "<![CDATA[") == 0)
        {
            i = skipTo(i + 9, "]]>");
            continue;
        }
        if (text.compare(i, 2, "<?") == 0)
        {
            i = skipTo(i + 2, "?>");
            continue;
        }
        if (text.compare(i, 2, "<!") == 0)
        {
            i = skipTo(i + 2, ">");
            continue;
        }
        // A tag: find its '>' outside quoted attribute values.
        std::size_t j = i + 1;
        char quote = 0;
        for (; j < text.size(); ++j)
        {
            if (quote)
                quote = text[j] == quote ? 0 : quote;
            else if (text[j] == '"' || text[j] == '\'')
                quote = text[j];
            else if (text[j] == '>')
                break;
        }
        if (j >= text.size())
            throw simox::Exception(fileName + ": a tag without '>'");
        const bool closing = text[i + 1] == '/';
        const bool selfClosing = !closing && text[j - 1] == '/';
        std::size_t n = i + (closing ? 2 : 1);
        const std::size_t nameBegin = n;
        while (n < j && !std::isspace(static_cast<unsigned char>(text[n])) && text[n] != '/' && text[n] != '>')
            ++n;
        const std::string_view name(text.data() + nameBegin, n - nameBegin);
        if (closing)
        {
            --depth;
            if (depth == 1 && openSet != std::string::npos)
            {
                layout.graspSets.emplace_back(openSet, j + 1);
                openSet = std::string::npos;
            }
            if (depth == 0 && layout.rootEndTag == std::string::npos)
                layout.rootEndTag = i;
        }
        else
        {
            if (depth == 0 && !rootSeen)
            {
                rootSeen = true;
                layout.rootStartEnd = j + 1;
                if (selfClosing)
                    layout.rootSelfClosing = j - 1;
            }
            if (depth == 1 && equalsIgnoringCase(name, "GraspSet"))
            {
                if (selfClosing)
                    layout.graspSets.emplace_back(i, j + 1);
                else
                    openSet = i;
            }
            if (!selfClosing)
                ++depth;
        }
        i = j + 1;
    }
    return layout;
}

/// The whitespace before `at` on its line, when only whitespace precedes it there.
std::string indentBefore(const std::string& text, std::size_t at, std::size_t& lineStart)
{
    lineStart = text.rfind('\n', at == 0 ? 0 : at - 1);
    lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
    if (at < lineStart)
        lineStart = at;
    const std::string before = text.substr(lineStart, at - lineStart);
    for (char c : before)
        if (c != ' ' && c != '\t')
        {
            lineStart = at;
            return "";
        }
    return before;
}

} // namespace

std::string withGraspSet(const std::string& objectXml, const io::GraspSetSpec& set,
                         const std::string& fileName)
{
    SIMOX_THROW_IF(set.name.empty() || set.robotType.empty() || set.endEffector.empty(),
                   fileName + ": expected a grasp set with a name, a robot type and an end "
                              "effector, got name '" + set.name + "', robot type '" +
                       set.robotType + "', end effector '" + set.endEffector + "'");
    const xml::Document document = xml::Document::parse(objectXml, fileName);
    const xml::Element& root = document.root();
    SIMOX_THROW_IF(root.name() != "ManipulationObject",
                   fileName + ": expected a <ManipulationObject> file, got <" + root.name() + ">");
    SIMOX_THROW_IF(root.firstChild("File") != nullptr,
                   fileName + ": the object is defined in the file its <File> names; write the "
                              "grasp set there");
    const std::vector<const xml::Element*> parsedSets = root.childrenNamed("GraspSet");
    const Layout layout = scan(objectXml, fileName);
    SIMOX_THROW_IF(layout.graspSets.size() != parsedSets.size(),
                   fileName + ": expected to find the " + std::to_string(parsedSets.size()) +
                       " <GraspSet> elements of the object in its text, got " +
                       std::to_string(layout.graspSets.size()));
    for (std::size_t k = 0; k < parsedSets.size(); ++k)
    {
        const xml::Attribute* name = parsedSets[k]->attribute("name");
        if (!name || name->value != set.name)
            continue;
        // Replace this one, from its line's indentation to the end of its end tag.
        std::size_t lineStart = 0;
        const std::string indent = indentBefore(objectXml, layout.graspSets[k].first, lineStart);
        std::size_t end = layout.graspSets[k].second;
        if (end < objectXml.size() && objectXml[end] == '\n' && lineStart != layout.graspSets[k].first)
            ++end;
        std::string block = io::writeGraspSet(set, indent);
        if (lineStart == layout.graspSets[k].first && !block.empty() && block.back() == '\n' &&
            end < objectXml.size() && objectXml[end] != '\n')
            block.pop_back();
        return objectXml.substr(0, lineStart) + block + objectXml.substr(end);
    }
    if (layout.rootSelfClosing != std::string::npos)
    {
        // <ManipulationObject .../>: open it, add the set, close it.
        return objectXml.substr(0, layout.rootSelfClosing) + ">\n" + io::writeGraspSet(set, "\t") +
               "</" + root.name() + ">" + objectXml.substr(layout.rootSelfClosing + 2);
    }
    SIMOX_THROW_IF(layout.rootEndTag == std::string::npos, fileName + ": the root has no end tag");
    std::size_t lineStart = 0;
    const std::string rootIndent = indentBefore(objectXml, layout.rootEndTag, lineStart);
    // Indented like the root's first child line, else one tab deeper than the root's end tag.
    std::string childIndent = rootIndent + "\t";
    const std::size_t nextLine = objectXml.find('\n', layout.rootStartEnd);
    if (nextLine != std::string::npos && nextLine + 1 < layout.rootEndTag)
    {
        const std::size_t text = objectXml.find_first_not_of(" \t", nextLine + 1);
        if (text != std::string::npos && text > nextLine + 1 && objectXml[text] == '<')
            childIndent = objectXml.substr(nextLine + 1, text - nextLine - 1);
    }
    const std::string block = io::writeGraspSet(set, childIndent);
    if (lineStart == layout.rootEndTag && rootIndent.empty() && lineStart > 0 &&
        objectXml[lineStart - 1] != '\n')
        return objectXml.substr(0, lineStart) + "\n" + block + objectXml.substr(lineStart);
    return objectXml.substr(0, lineStart) + block + objectXml.substr(lineStart);
}

void writeGraspSetIntoObjectFile(const std::string& path, const io::GraspSetSpec& set)
{
    std::ifstream in(path, std::ios::binary);
    SIMOX_THROW_IF(!in, "cannot read object file " + path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string updated = withGraspSet(text.str(), set, path);
    // The new text must read back with the set in it before it replaces the file.
    const std::vector<io::GraspSetSpec> check = [&]
    {
        const xml::Document document = xml::Document::parse(updated, path);
        std::vector<io::GraspSetSpec> sets;
        const simox::WarningSink quiet = [](const simox::Warning&) {};
        for (const xml::Element* e : document.root().childrenNamed("GraspSet"))
            sets.push_back(io::detail::parseGraspSet(*e, path, quiet));
        return sets;
    }();
    std::size_t found = 0;
    for (const io::GraspSetSpec& s : check)
        found += s.name == set.name && s.grasps.size() == set.grasps.size();
    SIMOX_THROW_IF(found != 1, path + ": the written grasp set did not read back; file not changed");
    writeFileAtomically(path, updated);
}

std::vector<io::GraspSetSpec> readGraspSets(const std::string& path)
{
    const xml::Document document = xml::Document::parseFile(path);
    const xml::Element& root = document.root();
    SIMOX_THROW_IF(root.name() != "ManipulationObject",
                   path + ": expected a <ManipulationObject> file, got <" + root.name() + ">");
    std::vector<io::GraspSetSpec> sets;
    const simox::WarningSink warnings = stderrWarningSink();
    for (const xml::Element* e : root.childrenNamed("GraspSet"))
        sets.push_back(io::detail::parseGraspSet(*e, path, warnings));
    return sets;
}

} // namespace simox::grasping
