// A single-pass, non-recursive XML reader that accepts what rapidxml (flags 0) accepts, which is
// what Simox's data files were written against. See docs: shared spec simox-xml-format.md §1.1.

#include <simox/core/exception.hpp>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <unordered_map>
#include <simox/xml/xml_document.hpp>

namespace simox::xml
{

namespace
{

const char* const kParsePrefix = "Could not parse data in xml definition: ";

// The whitespace set of rapidxml (and XML): no form feed, no vertical tab.
inline bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// rapidxml's node_name_pred, plus '<' so that "<a<b>" reports a missing '>' instead of
// inventing the name "a<b".
inline bool isNameChar(char c)
{
    return !isSpace(c) && c != '/' && c != '>' && c != '?' && c != '<' && c != '\0';
}

// rapidxml's attribute_name_pred.
inline bool isAttributeNameChar(char c)
{
    return !isSpace(c) && c != '/' && c != '<' && c != '>' && c != '=' && c != '?' && c != '!' &&
           c != '\0';
}

inline char asciiLower(char c)
{
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        if (asciiLower(a[i]) != asciiLower(b[i]))
            return false;
    }
    return true;
}

bool startsWith(const char* p, const char* end, std::string_view prefix)
{
    return static_cast<std::size_t>(end - p) >= prefix.size() &&
           std::memcmp(p, prefix.data(), prefix.size()) == 0;
}

// Names in messages are cut so that binary garbage cannot produce megabyte-long messages.
std::string shown(std::string_view name)
{
    constexpr std::size_t kMax = 80;
    if (name.size() <= kMax)
        return std::string(name);
    return std::string(name.substr(0, kMax)) + "...";
}

void appendUtf8(std::string& out, unsigned long code)
{
    if (code < 0x80)
    {
        out += static_cast<char>(code);
    }
    else if (code < 0x800)
    {
        out += static_cast<char>(0xC0 | (code >> 6));
        out += static_cast<char>(0x80 | (code & 0x3F));
    }
    else if (code < 0x10000)
    {
        out += static_cast<char>(0xE0 | (code >> 12));
        out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code & 0x3F));
    }
    else
    {
        out += static_cast<char>(0xF0 | (code >> 18));
        out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code & 0x3F));
    }
}

// Counts '\n' in [from, to) eight bytes at a time; std::count is not vectorized at -O2 and line
// counting was the largest single cost of parsing.
int countNewlines(const char* from, const char* to)
{
    constexpr std::uint64_t kOnes = 0x0101010101010101ull;
    constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7Full;
    int n = 0;
    for (; to - from >= 8; from += 8)
    {
        std::uint64_t word;
        std::memcpy(&word, from, 8);
        const std::uint64_t x = word ^ (kOnes * '\n'); // zero bytes where '\n' was
        // High bit set exactly in the zero bytes (no borrow between bytes, unlike x - kOnes).
        const std::uint64_t zero = ~(((x & kLow7) + kLow7) | x | kLow7);
        // Sum the 0/1 bytes into the top byte (a portable popcount for this shape).
        n += static_cast<int>(((zero >> 7) * kOnes) >> 56);
    }
    for (; from < to; ++from)
        n += *from == '\n';
    return n;
}

int hexValue(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

} // namespace

// ------------------------------------------------------------------------------------------------
// Element

bool Element::is(std::string_view name) const
{
    return equalsIgnoreCase(name_, name);
}

const Attribute* Element::attribute(std::string_view name) const
{
    for (const Attribute& a : attributes_)
    {
        if (equalsIgnoreCase(a.name, name))
            return &a;
    }
    return nullptr;
}

const Attribute* Element::attributeExact(std::string_view name) const
{
    for (const Attribute& a : attributes_)
    {
        if (a.name == name)
            return &a;
    }
    return nullptr;
}

const Element* Element::firstChild(std::string_view name) const
{
    for (const auto& c : children_)
    {
        if (c->is(name))
            return c.get();
    }
    return nullptr;
}

std::vector<const Element*> Element::childrenNamed(std::string_view name) const
{
    std::vector<const Element*> result;
    for (const auto& c : children_)
    {
        if (c->is(name))
            result.push_back(c.get());
    }
    return result;
}

// ------------------------------------------------------------------------------------------------
// Parser

class Parser
{
  public:
    Parser(std::string_view text, const std::string* file)
        : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()), file_(file),
          lineScan_(text.data())
    {
        if (startsWith(p_, end_, "\xEF\xBB\xBF"))
            p_ += 3;
    }

    ~Parser() { dismantle(std::move(document_)); }

    Parser(const Parser&) = delete;
    Parser& operator=(const Parser&) = delete;

    std::unique_ptr<Element> run();

    /// Destroys a tree without recursion: the implicit ~Element recurses once per nesting level,
    /// which overflows the stack for very deep documents.
    static void dismantle(std::unique_ptr<Element> root) noexcept;

  private:
    int lineAt(const char* pos);
    /// Refuses what is not UTF-8 text: UTF-16/32, another declared encoding, NUL bytes,
    /// malformed UTF-8 sequences (which would otherwise reach names and JSON output).
    void checkEncoding();
    [[noreturn]] void fail(const char* pos, const std::string& reason);
    [[noreturn]] void failAtLine(int line, const std::string& reason);

    Element& current() { return stack_.empty() ? *document_ : *stack_.back(); }
    void addText(std::string_view raw, bool decode, const char* where);
    void decodeInto(std::string_view raw, std::string& out, const char* where);

    void parseStartTag();
    void parseEndTag();
    void skipPast(std::string_view terminator, std::size_t from, const char* what);
    void skipDoctype();
    void skipUnknownMarkup();

    const char* begin_;
    const char* p_;
    const char* end_;
    const std::string* file_;

    // Lines are counted lazily up to the position asked for, so the input is scanned once.
    const char* lineScan_;
    int line_ = 1;

    std::unique_ptr<Element> document_;
    std::vector<Element*> stack_; // open elements, innermost last
    std::string scratch_;
    std::vector<Attribute> attributes_; // reused, so each element gets an exactly sized vector
    /// The earlier attribute of the element being read whose name equals `name` ignoring case.
    const Attribute* earlierAttribute(std::string_view name);
    // Folded name -> index in attributes_, for elements with many attributes (else quadratic).
    std::unordered_map<std::string, std::size_t> attributeIndex_;
    std::size_t indexed_ = 0; // attributes_[0, indexed_) are in attributeIndex_
};

void Parser::dismantle(std::unique_ptr<Element> root) noexcept
{
    if (!root)
        return;
    try
    {
        std::vector<std::unique_ptr<Element>> pending;
        pending.push_back(std::move(root));
        while (!pending.empty())
        {
            std::unique_ptr<Element> e = std::move(pending.back());
            pending.pop_back();
            for (auto& child : e->children_)
                pending.push_back(std::move(child));
            // `e` dies here with only empty slots left in children_.
        }
    }
    catch (...)
    {
        // Out of memory: whatever is left is destroyed recursively, which is fine unless deep.
    }
}

int Parser::lineAt(const char* pos)
{
    if (pos < lineScan_)
    {
        lineScan_ = begin_;
        line_ = 1;
    }
    line_ += countNewlines(lineScan_, pos);
    lineScan_ = pos;
    return line_;
}

void Parser::fail(const char* pos, const std::string& reason)
{
    failAtLine(lineAt(pos), reason);
}

void Parser::failAtLine(int line, const std::string& reason)
{
    throw simox::Exception(*file_, line, kParsePrefix + reason);
}

std::unique_ptr<Element> Parser::run()
{
    document_ = std::make_unique<Element>();
    document_->file_ = file_;
    checkEncoding();

    while (p_ < end_)
    {
        // Whitespace-only runs between tags are no text child (as in rapidxml); a run with
        // content keeps its leading whitespace, hence the remembered start.
        const char* runStart = p_;
        while (p_ < end_ && isSpace(*p_))
            ++p_;
        if (p_ == end_)
            break;

        if (*p_ != '<')
        {
            if (stack_.empty())
                fail(p_, "text outside of any element (expected '<')");
            const void* lt = std::memchr(p_, '<', static_cast<std::size_t>(end_ - p_));
            const char* runEnd = lt ? static_cast<const char*>(lt) : end_;
            addText(std::string_view(runStart, static_cast<std::size_t>(runEnd - runStart)), true,
                    runStart);
            p_ = runEnd;
            continue;
        }

        if (p_ + 1 == end_)
            fail(p_, "expected element name after '<'");
        const char next = p_[1];
        if (next == '/')
        {
            parseEndTag();
        }
        else if (next == '?')
        {
            const bool declaration =
                startsWith(p_, end_, "<?xml") && p_ + 5 < end_ && isSpace(p_[5]);
            skipPast("?>", 2,
                     declaration ? "unterminated XML declaration"
                                 : "unterminated processing instruction");
        }
        else if (next == '!')
        {
            if (startsWith(p_, end_, "<!--"))
            {
                // Ends at the first "-->", whatever "--" or "<!--" comes before it.
                skipPast("-->", 4, "unterminated comment");
            }
            else if (startsWith(p_, end_, "<![CDATA["))
            {
                const char* start = p_ + 9;
                const std::string_view rest(start, static_cast<std::size_t>(end_ - start));
                const std::size_t close = rest.find("]]>");
                if (close == std::string_view::npos)
                    fail(p_, "unterminated CDATA section");
                // rapidxml keeps a top-level CDATA node, which no loader looks at; drop it.
                if (!stack_.empty())
                    addText(rest.substr(0, close), false, start);
                p_ = start + close + 3;
            }
            else if (startsWith(p_, end_, "<!DOCTYPE") && p_ + 9 < end_ && isSpace(p_[9]))
            {
                skipDoctype();
            }
            else
            {
                skipUnknownMarkup();
            }
        }
        else
        {
            parseStartTag();
        }
    }

    if (!stack_.empty())
    {
        const Element& open = *stack_.back();
        fail(end_, "element <" + shown(open.name_) + "> opened on line " +
                       std::to_string(open.line_) + " is never closed");
    }
    if (document_->children_.empty())
        fail(end_, "no element in document");
    return std::move(document_);
}

namespace
{

/// Length of the well-formed UTF-8 sequence at p (1..4), or 0 when it is not one (overlong
/// forms, surrogates and code points above U+10FFFF included).
std::size_t utf8SequenceLength(const unsigned char* p, const unsigned char* end)
{
    const unsigned char c = p[0];
    if (c < 0x80)
        return 1;
    auto continuation = [&](std::size_t i) { return p + i < end && (p[i] & 0xC0) == 0x80; };
    if (c >= 0xC2 && c <= 0xDF)
        return continuation(1) ? 2 : 0;
    if (c >= 0xE0 && c <= 0xEF)
    {
        if (!continuation(1) || !continuation(2))
            return 0;
        if ((c == 0xE0 && p[1] < 0xA0) || (c == 0xED && p[1] >= 0xA0))
            return 0;
        return 3;
    }
    if (c >= 0xF0 && c <= 0xF4)
    {
        if (!continuation(1) || !continuation(2) || !continuation(3))
            return 0;
        if ((c == 0xF0 && p[1] < 0x90) || (c == 0xF4 && p[1] >= 0x90))
            return 0;
        return 4;
    }
    return 0;
}

std::string hexByte(unsigned char c)
{
    static const char* const digits = "0123456789ABCDEF";
    return std::string("0x") + digits[c >> 4] + digits[c & 0xF];
}

} // namespace

void Parser::checkEncoding()
{
    const auto* u = reinterpret_cast<const unsigned char*>(p_);
    const std::size_t n = static_cast<std::size_t>(end_ - p_);
    const char* const convert = "; Simox XML files are UTF-8 (convert it, e.g. iconv -f ";
    // Byte order marks and the NUL-interleaved "<?" of a UTF-16/32 file without one.
    if (n >= 4 && ((u[0] == 0xFF && u[1] == 0xFE && u[2] == 0 && u[3] == 0) ||
                   (u[0] == 0 && u[1] == 0 && u[2] == 0xFE && u[3] == 0xFF)))
        failAtLine(1, std::string("the file is UTF-32 (it begins with a UTF-32 byte order mark)") +
                          convert + "UTF-32 -t UTF-8)");
    if (n >= 2 && ((u[0] == 0xFF && u[1] == 0xFE) || (u[0] == 0xFE && u[1] == 0xFF) ||
                   (n >= 4 && u[0] == '<' && u[1] == 0 && u[2] != 0 && u[3] == 0) ||
                   (n >= 4 && u[0] == 0 && u[1] == '<' && u[2] == 0 && u[3] != 0)))
        failAtLine(1, std::string("the file is UTF-16 (") +
                          (u[0] == 0xFF || u[0] == 0xFE ? "it begins with a UTF-16 byte order mark"
                                                        : "every other byte is NUL") +
                          ")" + convert + "UTF-16 -t UTF-8)");
    // The declaration's encoding: only UTF-8 (and its subset ASCII) is read.
    if (startsWith(p_, end_, "<?xml") && n > 5 && isSpace(p_[5]))
    {
        const std::string_view text(p_, n);
        const std::size_t close = text.find("?>");
        const std::string_view declaration = text.substr(0, close);
        const std::size_t key = declaration.find("encoding");
        if (key != std::string_view::npos)
        {
            std::size_t q = key + 8;
            while (q < declaration.size() && (isSpace(declaration[q]) || declaration[q] == '='))
                ++q;
            if (q < declaration.size() && (declaration[q] == '"' || declaration[q] == '\''))
            {
                const char quote = declaration[q];
                const std::size_t stop = declaration.find(quote, q + 1);
                const std::string_view name = declaration.substr(
                    q + 1, stop == std::string_view::npos ? 0 : stop - q - 1);
                if (!equalsIgnoreCase(name, "UTF-8") && !equalsIgnoreCase(name, "UTF8") &&
                    !equalsIgnoreCase(name, "US-ASCII") && !equalsIgnoreCase(name, "ASCII"))
                    fail(p_ + key, "the XML declaration names the encoding '" + shown(name) + "'" +
                                       convert + shown(name) + " -t UTF-8)");
            }
        }
    }
    if (const void* nul = std::memchr(p_, '\0', n))
    {
        const char* at = static_cast<const char*>(nul);
        fail(at, "NUL byte at byte offset " + std::to_string(at - begin_) +
                     ": an XML file holds no NUL characters (is it a binary or a UTF-16 file?)");
    }
    const auto* end = u + n;
    for (const unsigned char* q = u; q < end;)
    {
        if (*q < 0x80)
        {
            ++q;
            continue;
        }
        const std::size_t length = utf8SequenceLength(q, end);
        if (length == 0)
        {
            const char* at = reinterpret_cast<const char*>(q);
            fail(at, "invalid UTF-8 (byte " + hexByte(*q) + " at byte offset " +
                         std::to_string(at - begin_) +
                         ")" + convert + "ISO-8859-1 -t UTF-8 if it is Latin-1)");
        }
        q += length;
    }
}

const Attribute* Parser::earlierAttribute(std::string_view name)
{
    // A scan for the few attributes an element usually has; an index beyond, so that one
    // element with very many attributes is not quadratic.
    constexpr std::size_t kScanned = 16;
    if (attributes_.size() < kScanned)
    {
        for (const Attribute& a : attributes_)
            if (equalsIgnoreCase(a.name, name))
                return &a;
        return nullptr;
    }
    auto folded = [](std::string_view text)
    {
        std::string out(text);
        for (char& c : out)
            c = asciiLower(c);
        return out;
    };
    for (; indexed_ < attributes_.size(); ++indexed_)
        attributeIndex_.emplace(folded(attributes_[indexed_].name), indexed_);
    const auto found = attributeIndex_.find(folded(name));
    return found != attributeIndex_.end() ? &attributes_[found->second] : nullptr;
}

void Parser::skipPast(std::string_view terminator, std::size_t from, const char* what)
{
    const char* start = p_ + from;
    const std::string_view rest(start, static_cast<std::size_t>(end_ - start));
    const std::size_t pos = rest.find(terminator);
    if (pos == std::string_view::npos)
        fail(p_, what);
    p_ = start + pos + terminator.size();
}

void Parser::skipDoctype()
{
    // As rapidxml: up to the first '>' outside square brackets (the internal subset).
    const char* open = p_;
    const char* q = p_ + 9;
    int depth = 0;
    while (q < end_ && (depth > 0 || *q != '>'))
    {
        if (*q == '[')
            ++depth;
        else if (*q == ']' && depth > 0)
            --depth;
        ++q;
    }
    if (q == end_)
        fail(open, "unterminated DOCTYPE declaration");
    p_ = q + 1;
}

void Parser::skipUnknownMarkup()
{
    // rapidxml skips other "<!..." constructs up to the next '>'.
    const void* gt = std::memchr(p_, '>', static_cast<std::size_t>(end_ - p_));
    if (!gt)
        fail(p_, "unterminated <!...> markup");
    p_ = static_cast<const char*>(gt) + 1;
}

void Parser::parseEndTag()
{
    const char* lt = p_;
    p_ += 2;
    const char* nameStart = p_;
    while (p_ < end_ && isNameChar(*p_))
        ++p_;
    const std::string_view name(nameStart, static_cast<std::size_t>(p_ - nameStart));
    if (stack_.empty())
        fail(lt, "end tag </" + shown(name) + "> with no open element");
    while (p_ < end_ && isSpace(*p_))
        ++p_;
    if (p_ == end_ || *p_ != '>')
        fail(p_, "expected '>' to close end tag </" + shown(name) + ">");
    ++p_;
    // Tolerant like rapidxml: the end tag closes the innermost element, whatever its name.
    stack_.pop_back();
}

void Parser::parseStartTag()
{
    const char* lt = p_;
    ++p_;
    const char* nameStart = p_;
    while (p_ < end_ && isNameChar(*p_))
        ++p_;
    if (p_ == nameStart)
        fail(lt, "expected element name after '<'");

    Element& parent = current();
    parent.children_.push_back(std::make_unique<Element>());
    Element* e = parent.children_.back().get();
    e->name_.assign(nameStart, static_cast<std::size_t>(p_ - nameStart));
    e->line_ = lineAt(lt);
    e->file_ = file_;

    while (p_ < end_ && isSpace(*p_))
        ++p_;
    attributes_.clear();
    attributeIndex_.clear();
    indexed_ = 0;
    while (p_ < end_ && isAttributeNameChar(*p_))
    {
        const char* attrStart = p_;
        while (p_ < end_ && isAttributeNameChar(*p_))
            ++p_;
        const std::string_view attrName(attrStart, static_cast<std::size_t>(p_ - attrStart));
        // Attributes are looked up ignoring case: a second one of the same name would be
        // silently ignored (the first wins), so it is an error.
        if (const Attribute* earlier = earlierAttribute(attrName))
            fail(attrStart, "attribute '" + shown(attrName) + "' given twice in <" +
                                shown(e->name_) + "> (first '" + shown(earlier->name) +
                                "' on line " + std::to_string(earlier->line) + ")");
        Attribute& attr = attributes_.emplace_back();
        attr.name.assign(attrName.data(), attrName.size());
        attr.line = lineAt(attrStart);

        while (p_ < end_ && isSpace(*p_))
            ++p_;
        if (p_ == end_ || *p_ != '=')
            fail(p_, "expected '=' after attribute name '" + shown(attr.name) + "'");
        ++p_;
        while (p_ < end_ && isSpace(*p_))
            ++p_;
        if (p_ == end_ || (*p_ != '"' && *p_ != '\''))
            fail(p_, "expected ' or \" to open the value of attribute '" + shown(attr.name) + "'");
        const char quote = *p_;
        const char* valueStart = p_ + 1;
        const void* close =
            std::memchr(valueStart, quote, static_cast<std::size_t>(end_ - valueStart));
        if (!close)
            fail(p_, "unterminated attribute value of '" + shown(attr.name) + "' in <" +
                         shown(e->name_) + ">");
        const char* valueEnd = static_cast<const char*>(close);
        decodeInto(std::string_view(valueStart, static_cast<std::size_t>(valueEnd - valueStart)),
                   attr.value, valueStart);
        p_ = valueEnd + 1;
        while (p_ < end_ && isSpace(*p_))
            ++p_;
    }
    if (!attributes_.empty())
    {
        e->attributes_.reserve(attributes_.size());
        std::move(attributes_.begin(), attributes_.end(), std::back_inserter(e->attributes_));
    }

    if (p_ < end_ && *p_ == '>')
    {
        ++p_;
        stack_.push_back(e);
        return;
    }
    if (p_ + 1 < end_ && p_[0] == '/' && p_[1] == '>')
    {
        p_ += 2;
        return;
    }
    fail(p_ < end_ ? p_ : end_, "expected '>' to close <" + shown(e->name_) + ">");
}

void Parser::addText(std::string_view raw, bool decode, const char* where)
{
    Element& e = current();
    // Only the first text child is the element's value; later runs are still decoded so that a
    // bad character reference is reported wherever it is, as rapidxml does.
    std::string& target = e.hasText_ ? scratch_ : e.text_;
    if (decode)
        decodeInto(raw, target, where);
    else
        target.assign(raw.data(), raw.size());
    e.hasText_ = true;
}

void Parser::decodeInto(std::string_view raw, std::string& out, const char* where)
{
    const char* p = raw.data();
    const char* end = p + raw.size();
    const void* amp = std::memchr(p, '&', raw.size());
    if (!amp)
    {
        out.assign(p, raw.size());
        return;
    }

    out.clear();
    out.reserve(raw.size());
    while (amp)
    {
        const char* a = static_cast<const char*>(amp);
        out.append(p, static_cast<std::size_t>(a - p));
        p = a;
        if (startsWith(a, end, "&amp;"))
        {
            out += '&';
            p += 5;
        }
        else if (startsWith(a, end, "&lt;"))
        {
            out += '<';
            p += 4;
        }
        else if (startsWith(a, end, "&gt;"))
        {
            out += '>';
            p += 4;
        }
        else if (startsWith(a, end, "&quot;"))
        {
            out += '"';
            p += 6;
        }
        else if (startsWith(a, end, "&apos;"))
        {
            out += '\'';
            p += 6;
        }
        else if (startsWith(a, end, "&#"))
        {
            const char* q = a + 2;
            const bool hex = q < end && *q == 'x';
            if (hex)
                ++q;
            const char* digits = q;
            unsigned long code = 0;
            for (; q < end; ++q)
            {
                const int d = hex ? hexValue(*q) : (*q >= '0' && *q <= '9' ? *q - '0' : -1);
                if (d < 0)
                    break;
                // Saturate: anything above 0x10FFFF is rejected below anyway.
                if (code <= 0x10FFFF)
                    code = code * (hex ? 16 : 10) + static_cast<unsigned long>(d);
            }
            const char* where2 = where + (a - raw.data());
            const std::string_view ref(a, static_cast<std::size_t>(q - a));
            if (q == end || *q != ';')
                fail(where2, "expected ';' to end the character reference '" + shown(ref) + "'");
            if (q == digits || code == 0 || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
                fail(where2, "invalid character reference '" + shown(ref) + ";'");
            appendUtf8(out, code);
            p = q + 1;
        }
        else
        {
            // Unknown entity: copied verbatim, as rapidxml does.
            out += '&';
            ++p;
        }
        amp = std::memchr(p, '&', static_cast<std::size_t>(end - p));
    }
    out.append(p, static_cast<std::size_t>(end - p));
}

// ------------------------------------------------------------------------------------------------
// Document

Document::Document() = default;
Document::Document(Document&&) noexcept = default;

Document& Document::operator=(Document&& other) noexcept
{
    if (this != &other)
    {
        Parser::dismantle(std::move(document_));
        document_ = std::move(other.document_);
        file_ = std::move(other.file_);
    }
    return *this;
}

Document::~Document()
{
    Parser::dismantle(std::move(document_));
}

Document Document::parse(std::string_view text, const std::string& fileName)
{
    Document doc;
    doc.file_ = std::make_unique<std::string>(fileName);
    Parser parser(text, doc.file_.get());
    doc.document_ = parser.run();
    return doc;
}

Document Document::parseFile(const std::string& path)
{
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f)
        throw simox::Exception("cannot open file '" + path + "'");
    std::string data;
    char buffer[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0)
        data.append(buffer, n);
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    // A directory opens fine on Linux and fails on the first read.
    if (failed)
        throw simox::Exception("cannot open file '" + path + "'");
    return parse(data, path);
}

} // namespace simox::xml
