// What the XML reader refuses as text (issue 18): not UTF-8 (UTF-16/32, another declared
// encoding, malformed sequences), NUL bytes, and an attribute given twice. Each with its line.
#include <simox/core/exception.hpp>
#include <simox/xml/xml_document.hpp>

#include <gtest/gtest.h>

#include <string>

namespace
{
using simox::xml::Document;

const std::string kPrefix = "Could not parse data in xml definition: ";

/// The message (after the common prefix) and line of the error parsing `text` gives.
std::pair<std::string, int> error(const std::string& text)
{
    try
    {
        Document::parse(text, "t.xml");
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(e.file(), "t.xml");
        EXPECT_EQ(e.message().rfind(kPrefix, 0), 0u) << e.message();
        return {e.message().substr(kPrefix.size()), e.line()};
    }
    ADD_FAILURE() << "no error for: " << text;
    return {"", 0};
}

TEST(XmlTextChecks, ValidUtf8OfEveryLengthIsRead)
{
    // 2-, 3- and 4-byte sequences at the edges of their ranges, in names, values and text.
    const std::string text = "<a \xC3\xA4=\"\xDF\xBF\xE0\xA0\x80\">\xE2\x82\xAC\xED\x9F\xBF\xEE\x80\x80"
                             "\xF0\x90\x80\x80\xF4\x8F\xBF\xBF</a>";
    const Document doc = Document::parse(text, "t.xml");
    EXPECT_EQ(doc.root().attribute("\xC3\xA4")->value, "\xDF\xBF\xE0\xA0\x80");
    EXPECT_EQ(doc.root().text(), "\xE2\x82\xAC\xED\x9F\xBF\xEE\x80\x80\xF0\x90\x80\x80\xF4\x8F\xBF\xBF");
    EXPECT_NO_THROW(Document::parse("<?xml version='1.0' encoding='utf-8'?><a/>", "t.xml"));
    EXPECT_NO_THROW(Document::parse("<?xml version=\"1.0\" encoding=\"US-ASCII\"?><a/>", "t.xml"));
    EXPECT_NO_THROW(Document::parse("\xEF\xBB\xBF<?xml version=\"1.0\"?><a/>", "t.xml"));
}

TEST(XmlTextChecks, MalformedUtf8IsRefusedAtItsLine)
{
    struct Case
    {
        std::string bytes;
        std::string shown;
    };
    const Case cases[] = {
        {"\xE4", "0xE4"},             // Latin-1 a-umlaut
        {"\x80", "0x80"},             // a lone continuation byte
        {"\xC0\xAF", "0xC0"},         // overlong '/'
        {"\xE0\x80\xAF", "0xE0"},     // overlong, 3 bytes
        {"\xED\xA0\x80", "0xED"},     // a UTF-16 surrogate
        {"\xF4\x90\x80\x80", "0xF4"}, // above U+10FFFF
        {"\xF8\x88\x80\x80\x80", "0xF8"},
        {"\xC3", "0xC3"},             // cut short at the end
    };
    for (const Case& c : cases)
    {
        const std::string text = "<a>\n<!-- x -->\n<b v='" + c.bytes + "'/></a>";
        const auto [message, line] = error(text);
        EXPECT_EQ(line, 3) << c.shown;
        EXPECT_EQ(message, "invalid UTF-8 (byte " + c.shown + " at byte offset " + std::to_string(text.find(c.bytes)) +
                               "); Simox XML files are UTF-8 (convert it, e.g. iconv -f ISO-8859-1 -t UTF-8 if it is "
                               "Latin-1)")
            << c.shown;
    }
}

TEST(XmlTextChecks, OtherEncodingsAreNamed)
{
    auto [message, line] = error("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<a>\xE4</a>");
    EXPECT_EQ(line, 1);
    EXPECT_EQ(message, "the XML declaration names the encoding 'ISO-8859-1'; Simox XML files are UTF-8 (convert "
                       "it, e.g. iconv -f ISO-8859-1 -t UTF-8)");
    std::tie(message, line) = error(std::string("\xFF\xFE<\0a\0/\0>\0", 10));
    EXPECT_EQ(line, 1);
    EXPECT_NE(message.find("the file is UTF-16 (it begins with a UTF-16 byte order mark)"), std::string::npos) << message;
    std::tie(message, line) = error(std::string("\0<\0a\0/\0>", 8));
    EXPECT_NE(message.find("the file is UTF-16 (every other byte is NUL)"), std::string::npos) << message;
    std::tie(message, line) = error(std::string("\xFF\xFE\0\0<\0\0\0", 8));
    EXPECT_NE(message.find("the file is UTF-32"), std::string::npos) << message;
}

TEST(XmlTextChecks, NulBytesAreRefusedAtTheirLine)
{
    const std::string text = std::string("<a>\n\n<b>x\0y</b></a>", 19);
    const auto [message, line] = error(text);
    EXPECT_EQ(line, 3);
    EXPECT_EQ(message, "NUL byte at byte offset 9: an XML file holds no NUL characters (is it a binary or a "
                       "UTF-16 file?)");
}

TEST(XmlTextChecks, AnAttributeGivenTwiceIsRefused)
{
    auto [message, line] = error("<a>\n<b x='1'\n   x='2'/></a>");
    EXPECT_EQ(line, 3);
    EXPECT_EQ(message, "attribute 'x' given twice in <b> (first 'x' on line 2)");
    // Lookups ignore case (as Simox's), so names differing only in case are the same attribute.
    std::tie(message, line) = error("<a Name='1' name='2'/>");
    EXPECT_EQ(message, "attribute 'name' given twice in <a> (first 'Name' on line 1)");
    EXPECT_NO_THROW(Document::parse("<a x='1' y='1'><b x='2'/></a>", "t.xml"));
    // Past the first 16 attributes the check goes through an index: the same answers.
    std::string many = "<a";
    for (int i = 0; i < 40; ++i)
        many += " k" + std::to_string(i) + "='1'";
    EXPECT_NO_THROW(Document::parse(many + "/>", "t.xml"));
    std::tie(message, line) = error(many + " K3='2'/>");
    EXPECT_EQ(message, "attribute 'K3' given twice in <a> (first 'k3' on line 1)");
    std::tie(message, line) = error(many + "\n k39='2'/>");
    EXPECT_EQ(line, 2);
    EXPECT_EQ(message, "attribute 'k39' given twice in <a> (first 'k39' on line 1)");
}

} // namespace
