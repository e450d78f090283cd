// The tolerant XML reader: the rapidxml (flags 0) dialect Simox data is written in, its error
// messages and lines, and robustness against pathological input.

#include "shared_data.hpp"

#include <simox/core/exception.hpp>
#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <simox/xml/xml_document.hpp>
#include <string>

using simox::xml::Document;
using simox::xml::Element;

namespace
{

const std::string kPrefix = "Could not parse data in xml definition: ";

Document parse(const std::string& text)
{
    return Document::parse(text, "test.xml");
}

// Asserts that parsing fails with exactly `reason` (after the common prefix) on `line`.
void expectError(const std::string& text, const std::string& reason, int line)
{
    try
    {
        Document::parse(text, "test.xml");
        ADD_FAILURE() << "no error for: " << text;
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(e.message(), kPrefix + reason) << "input: " << text;
        EXPECT_EQ(e.line(), line) << "input: " << text;
        EXPECT_EQ(e.file(), "test.xml");
        EXPECT_EQ(std::string(e.what()),
                  "test.xml:" + std::to_string(line) + ": " + kPrefix + reason);
    }
}

// Parses anything; returns true when it parsed, false when it threw the project's exception.
// Any other outcome (another exception type, a crash) fails the test.
bool parsesOrThrows(const std::string& text)
{
    try
    {
        Document doc = Document::parse(text, "fuzz.xml");
        EXPECT_FALSE(doc.documentNode().children().empty());
        return true;
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(e.message().rfind(kPrefix, 0), 0u) << e.what();
        return false;
    }
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Structure

TEST(XmlDocument, ParsesElementsAttributesAndChildrenInOrder)
{
    Document doc = parse("<Robot name=\"Armar\" RootNode='Root'>\n"
                         "  <RobotNode name=\"a\"/>\n"
                         "  <RobotNode name=\"b\"><Child/></RobotNode>\n"
                         "  <Other/>\n"
                         "</Robot>\n");
    const Element& root = doc.root();
    EXPECT_EQ(root.name(), "Robot");
    ASSERT_EQ(root.attributes().size(), 2u);
    EXPECT_EQ(root.attributes()[0].name, "name");
    EXPECT_EQ(root.attributes()[0].value, "Armar");
    EXPECT_EQ(root.attributes()[1].name, "RootNode");
    EXPECT_EQ(root.attributes()[1].value, "Root");
    ASSERT_EQ(root.children().size(), 3u);
    EXPECT_EQ(root.children()[0]->attribute("name")->value, "a");
    EXPECT_EQ(root.children()[1]->attribute("name")->value, "b");
    ASSERT_EQ(root.children()[1]->children().size(), 1u);
    EXPECT_EQ(root.children()[1]->children()[0]->name(), "Child");
    EXPECT_EQ(root.children()[2]->name(), "Other");
    EXPECT_EQ(root.file(), "test.xml");
    EXPECT_EQ(doc.file(), "test.xml");
    EXPECT_EQ(root.children()[1]->children()[0]->file(), "test.xml");
}

TEST(XmlDocument, KeepsSeveralTopLevelElements)
{
    Document doc = parse("<A/><B x='1'/>\n<Scene/>");
    ASSERT_EQ(doc.documentNode().children().size(), 3u);
    EXPECT_EQ(doc.root().name(), "A");
    ASSERT_NE(doc.findTopLevel("scene"), nullptr);
    EXPECT_EQ(doc.findTopLevel("SCENE")->name(), "Scene");
    EXPECT_EQ(doc.findTopLevel("b")->attribute("X")->value, "1");
    EXPECT_EQ(doc.findTopLevel("Missing"), nullptr);
    EXPECT_EQ(doc.documentNode().name(), "");
}

TEST(XmlDocument, SelfClosingAndEmptyElements)
{
    Document doc = parse("<a><b/><c></c><d /><e x='1'/></a>");
    ASSERT_EQ(doc.root().children().size(), 4u);
    for (const auto& c : doc.root().children())
    {
        EXPECT_TRUE(c->children().empty());
        EXPECT_EQ(c->text(), "");
    }
}

TEST(XmlDocument, WhitespaceAroundAttributesAndNames)
{
    Document doc = parse("<a  x = \"1\"\n\ty\t=\n'2'   ></a   >");
    EXPECT_EQ(doc.root().attribute("x")->value, "1");
    EXPECT_EQ(doc.root().attribute("y")->value, "2");
}

TEST(XmlDocument, AttributesNeedNoSeparatingWhitespace)
{
    // rapidxml accepts this; so do we.
    Document doc = parse("<a x=\"1\"y='2'/>");
    EXPECT_EQ(doc.root().attribute("x")->value, "1");
    EXPECT_EQ(doc.root().attribute("y")->value, "2");
}

TEST(XmlDocument, BothQuoteStylesAndTheOtherQuoteInside)
{
    Document doc = parse("<a d=\"it's\" s='say \"hi\"' e=\"\" lt=\"a<b>c\"/>");
    EXPECT_EQ(doc.root().attribute("d")->value, "it's");
    EXPECT_EQ(doc.root().attribute("s")->value, "say \"hi\"");
    EXPECT_EQ(doc.root().attribute("e")->value, "");
    EXPECT_EQ(doc.root().attribute("lt")->value, "a<b>c");
}

TEST(XmlDocument, AttributeValueKeepsNewlines)
{
    Document doc = parse("<a v=\"1\n2\"/>");
    EXPECT_EQ(doc.root().attribute("v")->value, "1\n2");
}

// ---------------------------------------------------------------------------------------------
// Tolerant rules of rapidxml

TEST(XmlDocument, EndTagClosesInnermostElementWhateverItsName)
{
    Document doc = parse("<Robot><Transform><Translation x='1'/></Transfrom>"
                         "<Visualization><File>x.iv</Fil></Visualization></Robot>");
    const Element& root = doc.root();
    ASSERT_EQ(root.children().size(), 2u);
    EXPECT_EQ(root.children()[0]->name(), "Transform");
    ASSERT_EQ(root.children()[0]->children().size(), 1u);
    EXPECT_EQ(root.children()[0]->children()[0]->name(), "Translation");
    const Element* file = root.children()[1]->firstChild("file");
    ASSERT_NE(file, nullptr);
    EXPECT_EQ(file->text(), "x.iv");
}

TEST(XmlDocument, EndTagWithoutNameIsAccepted)
{
    Document doc = parse("<a><b>t</></a>");
    EXPECT_EQ(doc.root().firstChild("b")->text(), "t");
}

TEST(XmlDocument, CommentEndsAtFirstCloser)
{
    // The "nested" comment of PlatformDemo.xml: one comment up to the first "-->".
    Document doc = parse("<Scene>\n"
                         "<!--GlobalPose>\n"
                         "  <!--Translation x='1' y='2'/-- >\n"
                         "</GlobalPose-->\n"
                         "<Robot name='r'/>\n"
                         "</Scene>");
    ASSERT_EQ(doc.root().children().size(), 1u);
    EXPECT_EQ(doc.root().children()[0]->name(), "Robot");
    EXPECT_EQ(doc.root().children()[0]->line(), 5);
    EXPECT_EQ(doc.root().text(), "");
}

TEST(XmlDocument, CommentWithDoubleDashesInside)
{
    Document doc = parse("<a><!-- a -- b --- c ---><b/><!----></a>");
    ASSERT_EQ(doc.root().children().size(), 1u);
    EXPECT_EQ(doc.root().children()[0]->name(), "b");
}

TEST(XmlDocument, CommentWhoseTextLooksLikeTags)
{
    Document doc = parse("<!-- <a> --><b/><!-- </b> -->");
    ASSERT_EQ(doc.documentNode().children().size(), 1u);
    EXPECT_EQ(doc.root().name(), "b");
}

TEST(XmlDocument, DeclarationPiAndDoctypeProduceNoNodes)
{
    Document doc = parse("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                         "<?xml-stylesheet href='x.xsl'?>\n"
                         "<!DOCTYPE Robot [\n"
                         "  <!ELEMENT Robot (RobotNode*)>\n"
                         "  <!ATTLIST Robot name CDATA #REQUIRED>\n"
                         "  <!ENTITY % e \"[nested]\">\n"
                         "]>\n"
                         "<Robot><?pi inside?><!DOCTYPE x><RobotNode/></Robot>\n"
                         "<?trailing pi?>");
    ASSERT_EQ(doc.documentNode().children().size(), 1u);
    const Element& root = doc.root();
    EXPECT_EQ(root.name(), "Robot");
    EXPECT_EQ(root.line(), 8);
    ASSERT_EQ(root.children().size(), 1u);
    EXPECT_EQ(root.children()[0]->name(), "RobotNode");
    EXPECT_EQ(root.text(), "");
}

TEST(XmlDocument, UnknownBangMarkupIsSkipped)
{
    Document doc = parse("<!ELEMENT x><a><!ATTLIST y>t</a>");
    EXPECT_EQ(doc.root().name(), "a");
    EXPECT_EQ(doc.root().text(), "t");
}

TEST(XmlDocument, CdataIsTextVerbatim)
{
    Document doc = parse("<a><![CDATA[ <b>&amp; ]] > ]]></a>");
    EXPECT_TRUE(doc.root().children().empty());
    EXPECT_EQ(doc.root().text(), " <b>&amp; ]] > ");
}

TEST(XmlDocument, TopLevelCdataIsIgnored)
{
    Document doc = parse("<![CDATA[x]]><a/>");
    EXPECT_EQ(doc.root().name(), "a");
}

TEST(XmlDocument, TextIsNotTrimmed)
{
    Document doc = parse("<File> a.iv </File>");
    EXPECT_EQ(doc.root().text(), " a.iv ");
    Document multi = parse("<a>\n  line1\n  line2\n</a>");
    EXPECT_EQ(multi.root().text(), "\n  line1\n  line2\n");
}

TEST(XmlDocument, TextIsFirstTextChild)
{
    Document doc = parse("<a>first<b/>second</a>");
    EXPECT_EQ(doc.root().text(), "first");
    Document after = parse("<a>\n  <b/>\n  after\n  <c/>later</a>");
    // Whitespace-only runs do not count; the run that does keeps its leading whitespace.
    EXPECT_EQ(after.root().text(), "\n  after\n  ");
    Document cdataFirst = parse("<a><![CDATA[c]]>t</a>");
    EXPECT_EQ(cdataFirst.root().text(), "c");
}

TEST(XmlDocument, WhitespaceOnlyTextIsNoTextChild)
{
    Document doc = parse("<a>   \n\t  </a>");
    EXPECT_EQ(doc.root().text(), "");
    Document between = parse("<a>  <b/>  </a>");
    EXPECT_EQ(between.root().text(), "");
    // An explicit CDATA section is text even when blank.
    Document cdata = parse("<a><![CDATA[  ]]></a>");
    EXPECT_EQ(cdata.root().text(), "  ");
}

TEST(XmlDocument, CommentSplitsTextRuns)
{
    Document doc = parse("<a>one<!-- c -->two</a>");
    EXPECT_EQ(doc.root().text(), "one");
}

// ---------------------------------------------------------------------------------------------
// Entities

TEST(XmlDocument, NamedEntitiesInTextAndAttributes)
{
    Document doc = parse("<a v=\"&amp;&lt;&gt;&quot;&apos;\" w='&quot;x&quot;'>"
                         "&lt;b&gt; &amp;amp; &quot;q&quot; &apos;s&apos;</a>");
    EXPECT_EQ(doc.root().attribute("v")->value, "&<>\"'");
    EXPECT_EQ(doc.root().attribute("w")->value, "\"x\"");
    EXPECT_EQ(doc.root().text(), "<b> &amp; \"q\" 's'");
}

TEST(XmlDocument, NumericReferencesBecomeUtf8)
{
    Document doc = parse("<a v='&#65;&#x42;&#xe9;'>&#x20AC;&#128512;&#10;&#x7F;&#xFFFF;</a>");
    EXPECT_EQ(doc.root().attribute("v")->value, "AB\xC3\xA9");
    EXPECT_EQ(doc.root().text(), "\xE2\x82\xAC\xF0\x9F\x98\x80\n\x7F\xEF\xBF\xBF");
    Document maxCode = parse("<a>&#x10FFFF;</a>");
    EXPECT_EQ(maxCode.root().text(), "\xF4\x8F\xBF\xBF");
    Document twoByte = parse("<a>&#x7FF;&#x800;</a>");
    EXPECT_EQ(twoByte.root().text(), "\xDF\xBF\xE0\xA0\x80");
}

TEST(XmlDocument, UnknownEntitiesAreCopiedVerbatim)
{
    Document doc = parse("<a v='AT&T &nbsp; &'>&unknown; & &AMP; &amp</a>");
    EXPECT_EQ(doc.root().attribute("v")->value, "AT&T &nbsp; &");
    EXPECT_EQ(doc.root().text(), "&unknown; & &AMP; &amp");
}

TEST(XmlDocument, EntityThatBecomesAQuoteDoesNotEndTheValue)
{
    Document doc = parse("<a v=\"x&quot;y\" z='1'/>");
    EXPECT_EQ(doc.root().attribute("v")->value, "x\"y");
    EXPECT_EQ(doc.root().attribute("z")->value, "1");
}

TEST(XmlDocument, BadNumericReferences)
{
    expectError("<a>&#65</a>", "expected ';' to end the character reference '&#65'", 1);
    expectError("<a>\n&#x41 </a>", "expected ';' to end the character reference '&#x41'", 2);
    expectError("<a>&#;</a>", "invalid character reference '&#;'", 1);
    expectError("<a>&#x;</a>", "invalid character reference '&#x;'", 1);
    expectError("<a>&#0;</a>", "invalid character reference '&#0;'", 1);
    expectError("<a>&#x110000;</a>", "invalid character reference '&#x110000;'", 1);
    expectError("<a>&#xD800;</a>", "invalid character reference '&#xD800;'", 1);
    expectError("<a>&#99999999999999999999999;</a>",
                "invalid character reference '&#99999999999999999999999;'", 1);
    expectError("<a\nv='\n\n&#zz;'/>", "expected ';' to end the character reference '&#'", 4);
    // Later text runs are checked too, as rapidxml decodes every data node.
    expectError("<a>ok<b/>\n&#1</a>", "expected ';' to end the character reference '&#1'", 2);
    // At the very end of the input.
    expectError("<a>&#", "expected ';' to end the character reference '&#'", 1);
}

// ---------------------------------------------------------------------------------------------
// Names and case

TEST(XmlDocument, LookupsIgnoreCaseButKeepSpelling)
{
    Document doc = parse("<RobotNode RootNode='r' limitless='true'>"
                         "<Joint/><JOINT/><joint/><Other/></RobotNode>");
    const Element& root = doc.root();
    EXPECT_EQ(root.name(), "RobotNode");
    EXPECT_TRUE(root.is("robotnode"));
    EXPECT_TRUE(root.is("ROBOTNODE"));
    EXPECT_TRUE(root.is("RobotNode"));
    EXPECT_FALSE(root.is("RobotNod"));
    EXPECT_FALSE(root.is("RobotNodes"));

    ASSERT_NE(root.attribute("rootnode"), nullptr);
    EXPECT_EQ(root.attribute("ROOTNODE")->name, "RootNode");
    EXPECT_EQ(root.attribute("ROOTNODE")->value, "r");
    EXPECT_EQ(root.attribute("missing"), nullptr);

    EXPECT_EQ(root.attributeExact("rootnode"), nullptr);
    ASSERT_NE(root.attributeExact("RootNode"), nullptr);
    ASSERT_NE(root.attributeExact("limitless"), nullptr);
    EXPECT_EQ(root.attributeExact("Limitless"), nullptr);

    ASSERT_NE(root.firstChild("joint"), nullptr);
    EXPECT_EQ(root.firstChild("joint")->name(), "Joint");
    EXPECT_EQ(root.firstChild("nothing"), nullptr);
    auto joints = root.childrenNamed("JoInT");
    ASSERT_EQ(joints.size(), 3u);
    EXPECT_EQ(joints[0]->name(), "Joint");
    EXPECT_EQ(joints[1]->name(), "JOINT");
    EXPECT_EQ(joints[2]->name(), "joint");
    EXPECT_TRUE(root.childrenNamed("none").empty());
}

TEST(XmlDocument, CaseFoldingIsAsciiOnly)
{
    Document doc = parse("<\xC3\x84x \xC3\xA4=''/>");
    EXPECT_TRUE(doc.root().is("\xC3\x84X"));
    EXPECT_FALSE(doc.root().is("\xC3\xA4x")); // no Unicode folding
    EXPECT_NE(doc.root().attribute("\xC3\xA4"), nullptr);
}

// rapidxml kept every duplicate and lookups returned the first: the second was silently ignored
// (issue 18). Lookups ignore case, so names differing only in case are duplicates too.
TEST(XmlDocument, DuplicateAttributesAreRefused)
{
    expectError("<a x='1' X='2' x='3'/>", "attribute 'X' given twice in <a> (first 'x' on line 1)", 1);
    expectError("<a x='1'\n x='3'/>", "attribute 'x' given twice in <a> (first 'x' on line 1)", 2);
}

TEST(XmlDocument, NamesWithPunctuation)
{
    Document doc = parse("<ns:Robot xmlns:ns='u' data-x.y='1'><a_b-c.d/></ns:Robot>");
    EXPECT_EQ(doc.root().name(), "ns:Robot");
    EXPECT_EQ(doc.root().attribute("XMLNS:NS")->value, "u");
    EXPECT_EQ(doc.root().attribute("data-x.y")->value, "1");
    EXPECT_EQ(doc.root().children()[0]->name(), "a_b-c.d");
}

// ---------------------------------------------------------------------------------------------
// Lines

TEST(XmlDocument, LinesOfElementsAndAttributes)
{
    Document doc = parse("<?xml version='1.0'?>\n"         // 1
                         "<!-- a\n"                        // 2
                         "  comment -->\n"                 // 3
                         "<Robot name='r'\n"               // 4
                         "       RootNode=\"x\">\n"        // 5
                         "  <A\n"                          // 6
                         "\n"                              // 7
                         "    v='1\n"                      // 8
                         "2' w='3'/>  <B/>\n"              // 9
                         "  <C><![CDATA[\n\n]]><D/></C>\n" // 10, D on 12
                         "</Robot>");
    const Element& root = doc.root();
    EXPECT_EQ(root.line(), 4);
    EXPECT_EQ(root.attribute("name")->line, 4);
    EXPECT_EQ(root.attribute("rootnode")->line, 5);
    const Element* a = root.firstChild("A");
    EXPECT_EQ(a->line(), 6);
    EXPECT_EQ(a->attribute("v")->line, 8);
    EXPECT_EQ(a->attribute("w")->line, 9);
    EXPECT_EQ(root.firstChild("B")->line(), 9);
    EXPECT_EQ(root.firstChild("C")->line(), 10);
    EXPECT_EQ(root.firstChild("C")->firstChild("D")->line(), 12);
}

TEST(XmlDocument, LinesStayExactAcrossLongAndOddRuns)
{
    // Runs of every length and alignment, so that no counting shortcut can miss a newline.
    std::string text = "<r>";
    int line = 1;
    std::vector<int> expected;
    for (int i = 0; i < 200; ++i)
    {
        const int spaces = i % 13;
        const int newlines = i % 5;
        text += std::string(static_cast<std::size_t>(spaces), ' ');
        for (int k = 0; k < newlines; ++k)
            text +=
                (k % 2 ? " \n" : "\n\t\n\n" + std::string(static_cast<std::size_t>(i % 9), 'x'));
        line += newlines + 2 * ((newlines + 1) / 2);
        text += "<e v='" + std::string(static_cast<std::size_t>(i % 11), '\n') + "'/>";
        expected.push_back(line);
        line += i % 11;
    }
    text += "</r>";
    Document doc = parse(text);
    ASSERT_EQ(doc.root().children().size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
    {
        EXPECT_EQ(doc.root().children()[i]->line(), expected[i]) << "element " << i;
        EXPECT_EQ(doc.root().children()[i]->attribute("v")->line, expected[i]) << "element " << i;
    }
}

TEST(XmlDocument, CrLfLinesCountOnce)
{
    Document doc = parse("<a>\r\n<b/>\r\n\r\n<c/></a>");
    EXPECT_EQ(doc.root().firstChild("b")->line(), 2);
    EXPECT_EQ(doc.root().firstChild("c")->line(), 4);
}

TEST(XmlDocument, Utf8BomIsSkipped)
{
    Document doc = parse("\xEF\xBB\xBF<a>\n<b/></a>");
    EXPECT_EQ(doc.root().name(), "a");
    EXPECT_EQ(doc.root().firstChild("b")->line(), 2);
}

// ---------------------------------------------------------------------------------------------
// Errors: message and line

TEST(XmlDocumentErrors, MissingCloseOfStartTag)
{
    expectError("<Robot>\n  <RobotNode name='x'\n</Robot>", "expected '>' to close <RobotNode>", 3);
    expectError("<a x='1' / >", "expected '>' to close <a>", 1);
    expectError("<a !x='1'/>", "expected '>' to close <a>", 1);
    expectError("<a>\n<b", "expected '>' to close <b>", 2);
    expectError("<a>\n<b x='1'\n", "expected '>' to close <b>", 3);
    expectError("<a/", "expected '>' to close <a>", 1);
    expectError("<a<b>", "expected '>' to close <a>", 1);
}

TEST(XmlDocumentErrors, ElementNeverClosed)
{
    expectError("<?xml version='1.0'?>\n\n<Robot>\n  <A/>\n",
                "element <Robot> opened on line 3 "
                "is never closed",
                5);
    // The innermost open element is named.
    expectError("<a>\n<b>\n<c/>\n</a>", "element <a> opened on line 1 is never closed", 4);
    expectError("<a>\n<b>text", "element <b> opened on line 2 is never closed", 2);
}

TEST(XmlDocumentErrors, EndTagWithoutOpenElement)
{
    expectError("<a/>\n</Foo>", "end tag </Foo> with no open element", 2);
    expectError("</Foo>", "end tag </Foo> with no open element", 1);
    expectError("<a></a></a>", "end tag </a> with no open element", 1);
}

TEST(XmlDocumentErrors, MalformedEndTag)
{
    expectError("<a>\n</a x>", "expected '>' to close end tag </a>", 2);
    expectError("<a></a", "expected '>' to close end tag </a>", 1);
    expectError("<a></", "expected '>' to close end tag </>", 1);
}

TEST(XmlDocumentErrors, UnterminatedConstructs)
{
    expectError("<a>\n<!-- never\nends -- >\n</a>", "unterminated comment", 2);
    expectError("<a><!--></a>", "unterminated comment", 1);
    expectError("<a><!---></a>", "unterminated comment", 1);
    expectError("<a>\n<b v=\"open/>\n</a>", "unterminated attribute value of 'v' in <b>", 2);
    expectError("<a v='x\"/>", "unterminated attribute value of 'v' in <a>", 1);
    expectError("<a>\n<![CDATA[x]]</a>", "unterminated CDATA section", 2);
    expectError("\n<?xml version='1.0'", "unterminated XML declaration", 2);
    expectError("<a><?pi ...</a>", "unterminated processing instruction", 1);
    expectError("<!DOCTYPE a [ <!ELEMENT a> \n<a/>", "unterminated DOCTYPE declaration", 1);
    expectError("<!ELEMENT", "unterminated <!...> markup", 1);
}

TEST(XmlDocumentErrors, AttributeSyntax)
{
    expectError("<a\n x>", "expected '=' after attribute name 'x'", 2);
    expectError("<a x y='1'/>", "expected '=' after attribute name 'x'", 1);
    expectError("<a x", "expected '=' after attribute name 'x'", 1);
    expectError("<a x=1/>", "expected ' or \" to open the value of attribute 'x'", 1);
    expectError("<a x=\n\n>", "expected ' or \" to open the value of attribute 'x'", 3);
    expectError("<a x=", "expected ' or \" to open the value of attribute 'x'", 1);
}

TEST(XmlDocumentErrors, NoElement)
{
    expectError("", "no element in document", 1);
    expectError("   \n\n  ", "no element in document", 3);
    expectError("<?xml version='1.0'?>\n<!-- only a comment -->\n", "no element in document", 3);
    expectError("\xEF\xBB\xBF", "no element in document", 1);
}

TEST(XmlDocumentErrors, StrayLessThanAndText)
{
    expectError("<", "expected element name after '<'", 1);
    expectError("<a>\n< b/></a>", "expected element name after '<'", 2);
    expectError("<a>1 < 2</a>", "expected element name after '<'", 1);
    expectError("<a>x<", "expected element name after '<'", 1);
    expectError("hello", "text outside of any element (expected '<')", 1);
    expectError("<a/>\n trailing", "text outside of any element (expected '<')", 2);
}

TEST(XmlDocumentErrors, LongNamesAreShortenedInMessages)
{
    const std::string name(1000, 'n');
    try
    {
        parse("<" + name + " x='1'");
        FAIL() << "no error";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_LT(e.message().size(), 200u);
        EXPECT_NE(e.message().find("nnn...>"), std::string::npos) << e.message();
    }
}

TEST(XmlDocumentErrors, EmptyFileNameGivesPlainMessage)
{
    try
    {
        Document::parse("<a>", "");
        FAIL() << "no error";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(std::string(e.what()), kPrefix + "element <a> opened on line 1 is never closed");
        EXPECT_EQ(e.line(), 1);
    }
}

// ---------------------------------------------------------------------------------------------
// Pathological input

TEST(XmlDocumentRobustness, DeepNestingDoesNotRecurse)
{
    const int depth = 100000;
    std::string text;
    text.reserve(static_cast<std::size_t>(depth) * 8);
    for (int i = 0; i < depth; ++i)
        text += "<a>\n";
    text += "leaf";
    for (int i = 0; i < depth; ++i)
        text += "</a>";
    {
        Document doc = parse(text);
        const Element* e = &doc.root();
        int levels = 1;
        while (!e->children().empty())
        {
            e = e->children().front().get();
            ++levels;
        }
        EXPECT_EQ(levels, depth);
        EXPECT_EQ(e->line(), depth);
        EXPECT_EQ(e->text(), "\nleaf");
        // Move-assigning over a deep document also releases it without recursion.
        doc = parse(text);
        EXPECT_EQ(doc.root().name(), "a");
    } // and the destructor

    // Unclosed and failing deep documents are released too.
    std::string open;
    for (int i = 0; i < depth; ++i)
        open += "<a>";
    EXPECT_THROW(parse(open), simox::Exception);
    EXPECT_THROW(parse(open + "<b"), simox::Exception);
}

TEST(XmlDocumentRobustness, ManySiblingsAndAttributes)
{
    std::string text = "<a>";
    for (int i = 0; i < 50000; ++i)
        text += "<b i='" + std::to_string(i) + "'/>";
    text += "<c";
    for (int i = 0; i < 1000; ++i)
        text += " a" + std::to_string(i) + "='" + std::to_string(i) + "'";
    text += "/></a>";
    Document doc = parse(text);
    EXPECT_EQ(doc.root().children().size(), 50001u);
    EXPECT_EQ(doc.root().firstChild("c")->attribute("A999")->value, "999");
}

TEST(XmlDocumentRobustness, EveryPrefixOfAValidDocumentFailsCleanly)
{
    const std::string text = "\xEF\xBB\xBF<?xml version='1.0'?><!DOCTYPE r [<!ELEMENT r>]>"
                             "<r a=\"1&amp;2\" b='&#x41;'><!-- c --><x>t&lt;</x>"
                             "<![CDATA[d]]><y/></r>";
    ASSERT_TRUE(parsesOrThrows(text));
    for (std::size_t n = 0; n < text.size(); ++n)
        EXPECT_FALSE(parsesOrThrows(text.substr(0, n))) << "prefix of length " << n;
}

TEST(XmlDocumentRobustness, RandomBytesAndMarkupSoup)
{
    std::mt19937 rng(12345);
    const std::string pieces[] = {"<",   ">",  "/",  "=",         "'",    "\"",         "<!--",
                                  "-->", "<?", "?>", "<![CDATA[", "]]>",  "<!DOCTYPE ", "[",
                                  "]",   "&",  "&#", "&#x",       ";",    "a",          " ",
                                  "\n",  "</", "/>", "<a>",       "</a>", "x='1'",      "\0"};
    int parsed = 0;
    for (int round = 0; round < 3000; ++round)
    {
        std::string text;
        const int len = static_cast<int>(rng() % 60);
        for (int i = 0; i < len; ++i)
        {
            if (round % 2 == 0)
                text += static_cast<char>(rng() % 256);
            else
                text += pieces[rng() % (sizeof(pieces) / sizeof(pieces[0]))];
        }
        if (parsesOrThrows(text))
            ++parsed;
    }
    // Some soups are valid documents; the point is that nothing crashed or hung.
    SUCCEED() << parsed << " random inputs parsed";
}

TEST(XmlDocumentRobustness, EmbeddedNulBytes)
{
    // Refused wherever they are (issue 18): no NUL reaches a name, a value or JSON output.
    const std::string nul = "NUL byte at byte offset ";
    const std::string why = ": an XML file holds no NUL characters (is it a binary or a UTF-16 file?)";
    expectError(std::string("<a v='x\0y'>p\0q</a>", 18), nul + "7" + why, 1);
    expectError(std::string("<a>\n<b/>p\0q</a>", 15), nul + "9" + why, 2);
    expectError(std::string("<a\0/>", 5), nul + "2" + why, 1);
}

// How fast it parses is measured by benchmarks/bench_xml_parse (docs/benchmarks.md), not here.
TEST(XmlDocumentRobustness, ParsesALargeDocument)
{
    // About 680 KB in the style of a robot file.
    std::string text = "<?xml version='1.0'?>\n<Robot Type='Big' RootNode='n0'>\n";
    for (int i = 0; i < 2000; ++i)
    {
        const std::string n = std::to_string(i);
        text += "  <!-- node " + n + " -->\n  <RobotNode name='n" + n +
                "'>\n    <Transform>\n      <Translation x='1.5' y='-2' z='3e2' "
                "units='mm'/>\n      <rollpitchyaw roll='0' pitch='0' yaw='90' "
                "units='degree'/>\n    </Transform>\n    <Visualization>\n      "
                "<File type='Inventor'>fullmodel/part" +
                n + ".iv</File>\n    </Visualization>\n    <Child name='n" + std::to_string(i + 1) +
                "'/>\n  </RobotNode>\n";
    }
    text += "</Robot>\n";
    ASSERT_GT(text.size(), 500000u);

    const Document doc = parse(text);
    ASSERT_EQ(doc.root().children().size(), 2000u);
    EXPECT_EQ(doc.root().children().back()->attribute("name")->value, "n1999");
    EXPECT_EQ(doc.root().children().back()->line(), 1 + 1 + 1999 * 11 + 1 + 1);
}

// ---------------------------------------------------------------------------------------------
// Files

TEST(XmlDocumentFile, MissingFileNamesThePath)
{
    const std::string path = "/nonexistent/dir/robot.xml";
    try
    {
        Document::parseFile(path);
        FAIL() << "no error";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(e.message(), "cannot open file '" + path + "'");
        EXPECT_EQ(e.line(), 0);
    }
}

TEST(XmlDocumentFile, DirectoryCannotBeParsed)
{
    const std::string dir = std::filesystem::temp_directory_path().string();
    try
    {
        Document::parseFile(dir);
        FAIL() << "no error";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(e.message(), "cannot open file '" + dir + "'");
    }
}

TEST(XmlDocumentFile, ReadsBinaryWithBomAndReportsFileInErrors)
{
    const auto dir = std::filesystem::temp_directory_path() /
                     ("simox_xml_test_" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir);
    const std::string good = (dir / "good.xml").string();
    const std::string bad = (dir / "bad.xml").string();
    {
        std::ofstream out(good, std::ios::binary);
        out << "\xEF\xBB\xBF<Robot>\r\n  <File>a.iv</File>\r\n</Robot>\r\n";
        std::ofstream outBad(bad, std::ios::binary);
        outBad << "<Robot>\n\n<Node\n";
    }
    Document doc = Document::parseFile(good);
    EXPECT_EQ(doc.file(), good);
    EXPECT_EQ(doc.root().file(), good);
    EXPECT_EQ(doc.root().firstChild("file")->text(), "a.iv");
    EXPECT_EQ(doc.root().firstChild("file")->line(), 2);
    try
    {
        Document::parseFile(bad);
        ADD_FAILURE() << "no error";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(e.file(), bad);
        EXPECT_EQ(e.line(), 4);
        EXPECT_EQ(e.message(), kPrefix + "expected '>' to close <Node>");
    }
    std::filesystem::remove_all(dir);
}

TEST(XmlDocumentShared, EveryShippedXmlFileParses)
{
    SIMOX_REQUIRE_SHARED("data/simox");
    int count = 0;
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(simox::test::sharedPath("data/simox")))
    {
        if (!entry.is_regular_file() || entry.path().extension() != ".xml")
            continue;
        ++count;
        try
        {
            Document doc = Document::parseFile(entry.path().string());
            EXPECT_FALSE(doc.root().name().empty()) << entry.path();
            EXPECT_GE(doc.root().line(), 1) << entry.path();
        }
        catch (const std::exception& e)
        {
            ADD_FAILURE() << entry.path() << ": " << e.what();
        }
    }
    EXPECT_GT(count, 0);
}

TEST(XmlDocumentShared, NestedCommentScenesParse)
{
    SIMOX_REQUIRE_SHARED("data/simox/scenes/examples/PlatformDemo/PlatformDemo.xml");
    SIMOX_REQUIRE_SHARED("data/simox/scenes/examples/IKRRT/planningHotSpot.xml");
    for (const char* rel : {"data/simox/scenes/examples/PlatformDemo/PlatformDemo.xml",
                            "data/simox/scenes/examples/IKRRT/planningHotSpot.xml"})
    {
        Document doc = Document::parseFile(simox::test::sharedPath(rel).string());
        ASSERT_NE(doc.findTopLevel("Scene"), nullptr) << rel;
        EXPECT_EQ(doc.root().name(), "Scene") << rel;
        EXPECT_FALSE(doc.root().children().empty()) << rel;
    }
}

// Parse times of the shared files: benchmarks/bench_xml_parse (docs/benchmarks.md).
