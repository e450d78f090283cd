#pragma once

#include <simox/core/export.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace simox::xml
{

/// One attribute as written in the file.
struct Attribute
{
    std::string name;
    std::string value; ///< entities already translated
    int line = 0;
};

/// One element of a parsed document. Immutable after parsing.
///
/// Lookups by name are case-insensitive (Simox lower-cases tag and attribute names before it
/// compares them); `name()` keeps the spelling of the file for messages and exact checks.
class SIMOX_CORE_EXPORT Element
{
public:
    const std::string& name() const { return name_; }
    /// True when name() equals `lowerName` ignoring ASCII case.
    bool is(std::string_view name) const;
    /// 1-based line of the start tag.
    int line() const { return line_; }
    /// The file the element was read from (for messages).
    const std::string& file() const { return *file_; }

    /// The element's value: its first text child, untrimmed, entities translated ("" if none).
    const std::string& text() const { return text_; }

    const std::vector<Attribute>& attributes() const { return attributes_; }
    /// First attribute whose name equals `name` ignoring case, or nullptr.
    const Attribute* attribute(std::string_view name) const;
    /// First attribute whose name equals `name` exactly, or nullptr.
    const Attribute* attributeExact(std::string_view name) const;

    /// Child elements in document order.
    const std::vector<std::unique_ptr<Element>>& children() const { return children_; }
    /// First child element whose name equals `name` ignoring case, or nullptr.
    const Element* firstChild(std::string_view name) const;
    /// All child elements whose name equals `name` ignoring case, in document order.
    std::vector<const Element*> childrenNamed(std::string_view name) const;

private:
    friend class Parser;
    std::string name_;
    int line_ = 0;
    const std::string* file_ = nullptr;
    std::string text_;
    bool hasText_ = false;
    std::vector<Attribute> attributes_;
    std::vector<std::unique_ptr<Element>> children_;
};

/// A parsed XML document, parsed as tolerantly as Simox's rapidxml-based reader:
///  - an end tag closes the innermost open element, whatever name it carries;
///  - a comment ends at the first `-->` (no check on `--` inside);
///  - the declaration, DOCTYPE and processing instructions produce no nodes; CDATA is text;
///  - both quote styles; the five named entities and numeric character references;
///  - several top-level elements are kept (loaders look for the first with the name they want).
/// Still an error (simox::Exception "FILE:LINE: Could not parse data in xml definition: ..."):
/// a missing `>`, an element still open at the end, an end tag with nothing open, an
/// unterminated comment or attribute value, a document with no element at all.
class SIMOX_CORE_EXPORT Document
{
public:
    /// Parses `text`; `fileName` is used in messages and by Element::file().
    static Document parse(std::string_view text, const std::string& fileName);
    /// Reads and parses a file; throws simox::Exception naming the file if it cannot be read.
    static Document parseFile(const std::string& path);

    Document(Document&&) noexcept;
    Document& operator=(Document&&) noexcept;
    ~Document();

    /// The first top-level element.
    const Element& root() const { return *document_->children().front(); }
    /// A pseudo-element whose children are the top-level elements.
    const Element& documentNode() const { return *document_; }
    /// First top-level element named `name` (ignoring case), or nullptr.
    const Element* findTopLevel(std::string_view name) const { return document_->firstChild(name); }
    const std::string& file() const { return *file_; }

private:
    Document();
    std::unique_ptr<std::string> file_;
    std::unique_ptr<Element> document_;
};

} // namespace simox::xml
