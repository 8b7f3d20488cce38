// URDF files made to hang, crash or exhaust the reader: cycles of joints, deep nesting, many
// attributes or elements, text that is not XML, DOCTYPEs with entities, and paths that are no
// regular file. Each is refused with its located message, and within seconds.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>

#include "scenario/ScenarioLoader.h"
#include "scenario/UrdfArm.h"

namespace spacearm::scenario {
namespace {

namespace fs = std::filesystem;

// The answer of `read` (a refusal's message, or "accepted"), which must come within `seconds`.
// A reader that hangs cannot be stopped from here: the test program ends, failed, rather than
// hang.
std::string answerWithin(const std::function<void()>& read, double seconds = 20) {
  auto answer = std::async(std::launch::async, [read] {
    try {
      read();
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  });
  if (answer.wait_for(std::chrono::duration<double>(seconds)) != std::future_status::ready) {
    std::fprintf(stderr, "the URDF reader gave no answer within %g s\n", seconds);
    std::_Exit(1);
  }
  return answer.get();
}

std::string refusal(const std::string& text, const UrdfArmLimits& limits = {}) {
  return answerWithin([&] { parseUrdfArm(text, "x.urdf", limits); });
}

// A valid 1-link arm, open at the end (10 lines): what follows is line 11.
const std::string kArmHead = R"(<robot name="h">
  <link name="base">
    <inertial><mass value="4"/><inertia ixx="0.4" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4"/></inertial>
  </link>
  <joint name="J2" type="continuous">
    <parent link="base"/><child link="link2"/><origin xyz="0.5 0 0"/>
  </joint>
  <link name="link2">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
)";
const std::string kArm = kArmHead + "</robot>\n";

TEST(UrdfHostile, TheArmTheseTestsChangeIsAccepted) {
  EXPECT_EQ(refusal(kArm), "accepted");
}

// urdfdom takes a link with two parents: walked naively, the chain goes round for ever (growing
// with each massive link, or in place with massless ones).
TEST(UrdfHostile, AFixedJointThatClosesACycleIsNamedWithItsLink) {
  for (const std::string inertial :
       {"",
        "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
        "iyz=\"0\" izz=\"1\"/></inertial>"})
    EXPECT_EQ(refusal(kArmHead +
                      "  <joint name=\"weld\" type=\"fixed\"><parent link=\"link2\"/>"
                      "<child link=\"frame\"/></joint>\n"
                      "  <link name=\"frame\">" +
                      inertial +
                      "</link>\n"
                      "  <joint name=\"back\" type=\"fixed\">\n"
                      "    <parent link=\"frame\"/><child link=\"link2\"/>\n"
                      "  </joint>\n</robot>\n"),
              "x.urdf:14:27: joint \"back\": closes a cycle of links: \"link2\" -> \"frame\" -> "
              "\"link2\"; a URDF's joints make a tree from the base")
        << (inertial.empty() ? "massless" : "massive");
}

// Its parent and child the same: once read as one arm link after another, up to the limit.
TEST(UrdfHostile, AJointFromALinkToItselfIsNamed) {
  for (const char* type : {"revolute", "continuous", "fixed"})
    EXPECT_EQ(refusal(kArmHead + "  <joint name=\"spin\" type=\"" + type +
                      "\"><parent link=\"link2\"/><child link=\"link2\"/>"
                      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
                      "</robot>\n"),
              "x.urdf:11:3: joint \"spin\": its parent and its child are the same link \"link2\": "
              "a joint joins two links")
        << type;
}

// A cycle the base does not reach: its links have parents, so none of them is a second root.
// And one through the base, which leaves no root: urdfdom refused it and leaked its links.
TEST(UrdfHostile, EveryCycleIsNamedBeforeUrdfdomReadsIt) {
  EXPECT_EQ(refusal(kArmHead +
                    "  <link name=\"a\"/><link name=\"b\"/>\n"
                    "  <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
                    "</joint>\n"
                    "  <joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/>"
                    "</joint>\n</robot>\n"),
            "x.urdf:13:51: joint \"ba\": closes a cycle of links: \"a\" -> \"b\" -> \"a\"; a "
            "URDF's joints make a tree from the base");
  EXPECT_EQ(refusal(kArmHead + "  <joint name=\"back\" type=\"fixed\"><parent link=\"link2\"/>"
                               "<child link=\"base\"/></joint>\n</robot>\n"),
            "x.urdf:11:57: joint \"back\": closes a cycle of links: \"base\" -> \"link2\" -> "
            "\"base\"; a URDF's joints make a tree from the base");
  // A long one is cut in the middle.
  std::string ring = "<robot name=\"r\">\n";
  for (int i = 0; i < 20; ++i)
    ring += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) +
            "\" type=\"fixed\"><parent link=\"l" + std::to_string(i) + "\"/><child link=\"l" +
            std::to_string((i + 1) % 20) + "\"/></joint>\n";
  EXPECT_EQ(refusal(ring + "</robot>\n"),
            "x.urdf:21:70: joint \"j19\": closes a cycle of links: \"l0\" -> \"l1\" -> \"l2\" -> "
            "\"l3\" -> ... -> \"l17\" -> \"l18\" -> \"l19\" -> \"l0\"; a URDF's joints make a "
            "tree from the base");
  // Two parents without a cycle: the second named.
  EXPECT_EQ(refusal(kArmHead + "  <link name=\"other\"/>\n"
                               "  <joint name=\"J3\" type=\"fixed\"><parent link=\"other\"/>"
                               "<child link=\"link2\"/></joint>\n</robot>\n"),
            "x.urdf:12:55: joint \"J3\": its child link \"link2\" already has a parent joint, "
            "\"J2\": a link has one parent joint");
}

// The check of the joints and the walk are linear: a chain of 12,000 fixed links (84,000 elements)
// is read at once.
TEST(UrdfHostile, ALongChainOfFixedLinksIsReadInLinearTime) {
  std::string chain = kArmHead;
  for (int i = 0; i < 12000; ++i)
    chain += "<joint name=\"f" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"" +
             (i == 0 ? std::string("link2") : "p" + std::to_string(i - 1)) + "\"/><child link=\"p" +
             std::to_string(i) + "\"/></joint><link name=\"p" + std::to_string(i) +
             "\"><inertial><mass value=\"1e-3\"/><inertia ixx=\"1e-6\" ixy=\"0\" ixz=\"0\" "
             "iyy=\"1e-6\" iyz=\"0\" izz=\"1e-6\"/></inertial></link>\n";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(refusal(chain + "</robot>\n"), "accepted");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10);
}

// 50,000 nested elements (350 KB) overflowed the stack of TinyXML, which recurses a level.
TEST(UrdfHostile, DeepNestingIsRefusedBeforeAnyParserSeesIt) {
  const int n = 50000;
  std::string deep = "<robot name=\"x\">";
  for (int i = 0; i < n; ++i) deep += "<a>";
  for (int i = 0; i < n; ++i) deep += "</a>";
  deep += "</robot>\n";
  ASSERT_GT(deep.size(), 350000u);
  // <robot> is level 1: the 64th <a> is level 65.
  const std::string expected =
      "x.urdf:1:" + std::to_string(17 + 63 * 3) +
      ": element <a>: nested more than 64 elements deep; a URDF needs fewer than 10";
  EXPECT_EQ(refusal(deep), expected);
  // Unclosed, or self-closed at the bottom: the same.
  EXPECT_EQ(refusal(deep.substr(0, 16 + 3 * n)), expected);
  // 64 levels are read: <robot>, <gazebo> and 62 more.
  std::string nested = kArmHead + "<gazebo>";
  for (int i = 0; i < 62; ++i) nested += "<a>";
  for (int i = 0; i < 62; ++i) nested += "</a>";
  EXPECT_EQ(refusal(nested + "</gazebo></robot>\n"), "accepted");
  EXPECT_EQ(refusal(nested + "<a/></gazebo></robot>\n"), "accepted");  // self-closed: no level
  std::string unclosed = kArmHead + "<gazebo>";
  for (int i = 0; i < 63; ++i) unclosed += "<a>";
  EXPECT_EQ(refusal(unclosed + "</robot>\n"),
            "x.urdf:11:" + std::to_string(9 + 62 * 3) +
                ": element <a>: nested more than 64 elements deep; a URDF needs fewer than 10");
}

// 40,000 attributes took 12 s: TinyXML compares each attribute's name with those before it.
TEST(UrdfHostile, ManyAttributesAreRefusedBeforeAnyParserSeesThem) {
  std::string many = "<robot name=\"x\"";
  for (int i = 0; i < 40000; ++i) many += " a" + std::to_string(i) + "=\"\"";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(refusal(many + "/>\n"),
            "x.urdf:1:1: element <robot>: has more than 64 attributes; a URDF element has at "
            "most 6");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2);
  // 64 are read (urdfdom ignores those it does not know); unquoted values count once each.
  std::string arm = kArm;
  std::string sixty_four = "<robot name=\"h\"";
  for (int i = 1; i < 64; ++i) sixty_four += " a" + std::to_string(i) + "=\"\"";
  EXPECT_EQ(refusal(arm.replace(0, 16, sixty_four + ">")), "accepted");
  std::string unquoted = "<robot name=\"h\"";
  for (int i = 1; i < 64; ++i) unquoted += " a" + std::to_string(i) + "=v";
  EXPECT_EQ(refusal(unquoted + ">"),
            "x.urdf:1:20: not well-formed XML: AttValue: \" or ' expected");
}

// Each element is a node in three trees (libxml2's, and TinyXML's twice); a small one is 4 bytes.
TEST(UrdfHostile, MoreElementsThanTheLimitAreRefused) {
  UrdfArmLimits limits;
  ASSERT_EQ(limits.max_xml_elements, 100000u);
  // kArmHead has 13 elements, <gazebo> is the 14th.
  auto gazebo = [](std::size_t elements) {
    std::string s = kArmHead + "<gazebo>\n";
    for (std::size_t i = 14; i < elements; ++i) s += "<a/>\n";
    return s + "</gazebo></robot>\n";
  };
  EXPECT_EQ(refusal(gazebo(100000)), "accepted");
  EXPECT_EQ(refusal(gazebo(100001)),
            "x.urdf:" + std::to_string(11 + 100001 - 14) +
                ":1: element <a>: the file has more than 100000 elements; a URDF arm needs a few "
                "thousand at most");
}

TEST(UrdfHostile, ATextOverTheSizeLimitIsRefusedAsAWhole) {
  UrdfArmLimits limits;
  EXPECT_EQ(limits.max_file_bytes, 16u << 20);
  limits.max_file_bytes = 1u << 20;
  std::string text = kArm + "<!--" + std::string((1u << 20) - kArm.size() - 7, ' ') + "-->";
  ASSERT_EQ(text.size(), 1u << 20);
  EXPECT_EQ(refusal(text, limits), "accepted");
  EXPECT_EQ(refusal(text + "\n", limits),
            "x.urdf: is 1048577 bytes, over the limit of 1 MiB for a URDF file");
}

// urdfdom quotes the attribute it cannot read: a message of a few hundred characters, not 8 MB.
TEST(UrdfHostile, AHugeAttributeUrdfdomRefusesIsQuotedInPart) {
  std::string text = kArm;
  text.replace(text.find("xyz=\"0.5 0 0\""), 13, "xyz=\"" + std::string(4000000, '1') + " 2\"");
  const std::string message = refusal(text);
  EXPECT_EQ(message.rfind("x.urdf:5:3: joint \"J2\": urdfdom refuses it: ", 0), 0u) << message;
  EXPECT_LT(message.size(), 500u) << message;
  EXPECT_NE(message.find("111...; Malformed parent origin element for joint [J2]"),
            std::string::npos)
      << message;
}

// TinyXML takes an unquoted value (and more that is not XML); libxml2 checks first.
TEST(UrdfHostile, TextThatIsNotXmlIsRefusedAtTheMistake) {
  EXPECT_EQ(refusal("<robot name=x>\n</robot>\n"),
            "x.urdf:1:13: not well-formed XML: AttValue: \" or ' expected");
  EXPECT_EQ(refusal(kArmHead + "  <link name=\"a\" name=\"b\"/>\n</robot>\n"),
            "x.urdf:11:26: not well-formed XML: Attribute name redefined");
  EXPECT_EQ(refusal(kArmHead + "  <link name=\"a\">&nbsp;</link>\n</robot>\n"),
            "x.urdf:11:24: not well-formed XML: Entity 'nbsp' not defined");
  EXPECT_EQ(refusal(kArm + "<robot name=\"second\"/>\n"),
            "x.urdf:12:1: not well-formed XML: Extra content at the end of the document");
  EXPECT_EQ(refusal(kArmHead + "<link name=\"\xff\"/></robot>"),
            "x.urdf:11:13: not well-formed XML: Input is not proper UTF-8, indicate encoding ! "
            "Bytes: 0xFF 0x22 0x2F 0x3E");
  EXPECT_EQ(refusal(""), "x.urdf: holds no element: not a URDF (XML) file");
  EXPECT_EQ(refusal(" \n"), "x.urdf: holds no element: not a URDF (XML) file");
  EXPECT_EQ(refusal(kArmHead),
            "x.urdf:10:10: not well-formed XML: Premature end of data in tag robot");
  // Namespaces are not URDF's: an undeclared prefix is still XML 1.0.
  EXPECT_EQ(refusal(kArmHead + "<gazebo><xacro:x a=\"1\"/></gazebo></robot>\n"), "accepted");
}

const std::string kHarmlessDoctype = R"(<?xml version="1.0"?>
<!DOCTYPE robot [
  <!ELEMENT robot ANY>
  <!-- a comment holding ]> and <!ENTITY x "y"> -->
  <!ATTLIST joint type (revolute|continuous|fixed) #REQUIRED name CDATA #IMPLIED>
  <?a processing instruction?>
]>)";

// A DOCTYPE was read as the root element. One that changes nothing urdfdom reads is taken as it
// is; the mistakes after it keep their lines and columns.
TEST(UrdfHostile, AHarmlessDoctypeIsAccepted) {
  const model::ManipulatorParameters plain = parseUrdfArm(kArm, "x.urdf");
  for (const std::string& doctype : {kHarmlessDoctype + "\n", std::string("<!DOCTYPE robot>\n"),
                                     std::string("<!DOCTYPE robot [<!ELEMENT robot ANY>]>\n")}) {
    const model::ManipulatorParameters p = parseUrdfArm(doctype + kArm, "x.urdf");
    ASSERT_EQ(p.bodies.size(), plain.bodies.size()) << doctype;
    EXPECT_EQ(p.bodies[1].mass, plain.bodies[1].mass);
    EXPECT_EQ(p.bodies[0].R, plain.bodies[0].R);
  }
  std::string mass_zero = kArm;
  mass_zero.replace(mass_zero.find("<mass value=\"1\"/>"), 17, "<mass value=\"-1\"/>");
  EXPECT_EQ(refusal(kHarmlessDoctype + "\n" + mass_zero),
            "x.urdf:16:15: link \"link2\": mass must be in (0, 1e+09] kg (got -1)");
  EXPECT_EQ(refusal(kHarmlessDoctype + mass_zero),
            "x.urdf:15:15: link \"link2\": mass must be in (0, 1e+09] kg (got -1)");
  EXPECT_EQ(refusal("<!DOCTYPE robot [<!ELEMENT robot ANY>]><arm/>"),
            "x.urdf:1:40: the root element must be <robot>");
}

// Entities are never expanded: a DOCTYPE that declares or refers to any is refused, and so are
// an external DTD and attribute defaults (which urdfdom would not apply).
TEST(UrdfHostile, ADoctypeWithEntitiesOrAnExternalDtdIsRefused) {
  std::string laughs = "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [\n <!ENTITY l0 \"lol\">\n";
  for (int i = 1; i < 10; ++i) {
    laughs += " <!ENTITY l" + std::to_string(i) + " \"";
    for (int k = 0; k < 10; ++k) laughs += "&l" + std::to_string(i - 1) + ";";
    laughs += "\">\n";
  }
  laughs += "]>\n<robot name=\"&l9;\"/>\n";
  const std::string entity =
      ": DOCTYPE: declares an entity: a DOCTYPE with entity declarations is not accepted (a URDF "
      "uses none, and their expansion can make a small file huge)";
  EXPECT_EQ(refusal(laughs), "x.urdf:3:2" + entity);
  EXPECT_EQ(refusal("<!DOCTYPE robot [\n<!-- -->\n<!ENTITY % p \"x\">]>\n" + kArm),
            "x.urdf:3:1" + entity);
  EXPECT_EQ(refusal("<!DOCTYPE robot [ %p; ]>\n" + kArm),
            "x.urdf:1:19: DOCTYPE: refers to a parameter entity: a DOCTYPE with entity "
            "declarations or references is not accepted");
  EXPECT_EQ(refusal("<!DOCTYPE robot SYSTEM \"robot.dtd\">\n" + kArm),
            "x.urdf:1:1: DOCTYPE: names an external DTD (SYSTEM): nothing outside the URDF file "
            "is read");
  EXPECT_EQ(
      refusal("<!DOCTYPE robot PUBLIC \"-//x//y\" \"http://example.invalid/r.dtd\">\n" + kArm),
      "x.urdf:1:1: DOCTYPE: names an external DTD (PUBLIC): nothing outside the URDF file "
      "is read");
  EXPECT_EQ(refusal("<!DOCTYPE robot [\n  <!ATTLIST link name CDATA \"base\">\n]>\n" + kArm),
            "x.urdf:2:3: DOCTYPE: <!ATTLIST> gives an attribute a default value, which urdfdom "
            "would not apply: write the attribute on the element");
  EXPECT_EQ(refusal("<!DOCTYPE robot [\n  <!ATTLIST link name CDATA #FIXED 'a'>\n]>\n" + kArm),
            "x.urdf:2:3: DOCTYPE: <!ATTLIST> gives an attribute a default value, which urdfdom "
            "would not apply: write the attribute on the element");
  // What is not a DOCTYPE at all is libxml2's to name.
  EXPECT_EQ(refusal("<!DOCTYPE robot [ junk ]>\n" + kArm).rfind("x.urdf:1:", 0), 0u);
}

// A scratch folder of this test program.
fs::path scratch() {
  const fs::path d =
      fs::temp_directory_path() / ("spacearm-urdf-hostile-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string loadRefusal(const fs::path& path) {
  return answerWithin([&] { loadUrdfArm(path.string()); });
}

// A symbolic link loop read "no such file"; a pipe could block the reader; /dev/zero never ends.
TEST(UrdfHostile, APathThatIsNoRegularFileIsRefusedWithTheReason) {
  const fs::path d = scratch();
  fs::remove(d / "loop.urdf");
  fs::create_symlink("loop.urdf", d / "loop.urdf");
  EXPECT_EQ(loadRefusal(d / "loop.urdf"),
            (d / "loop.urdf").string() + ": cannot open: Too many levels of symbolic links");
  fs::remove(d / "fifo.urdf");
  ASSERT_EQ(::mkfifo((d / "fifo.urdf").c_str(), 0600), 0);
  EXPECT_EQ(loadRefusal(d / "fifo.urdf"), (d / "fifo.urdf").string() +
                                              ": is a pipe (FIFO), not a regular file; refusing to "
                                              "read it");
  fs::remove(d / "zero.urdf");
  fs::create_symlink("/dev/zero", d / "zero.urdf");
  EXPECT_EQ(loadRefusal(d / "zero.urdf"),
            (d / "zero.urdf").string() +
                ": is a character device, not a regular file; refusing "
                "to read it");
  EXPECT_EQ(loadRefusal(d), d.string() + ": is a folder, not a regular file; refusing to read it");
  // Over 16 MiB: refused from its size, before it is read.
  std::ofstream(d / "big.urdf").close();
  fs::resize_file(d / "big.urdf", (16u << 20) + 1);
  EXPECT_EQ(loadRefusal(d / "big.urdf"),
            (d / "big.urdf").string() +
                ": is 16777217 bytes, over the limit of 16 MiB for this kind of file");
  // From a scenario: located at its `urdf` key.
  EXPECT_EQ(answerWithin([&] {
              parseScenario("[system]\nurdf = \"loop.urdf\"\n", (d / "s.toml").string());
            }),
            (d / "s.toml").string() +
                ":2:8: system.urdf: loop.urdf: cannot open: Too many levels of symbolic links");
  EXPECT_EQ(answerWithin([&] {
              parseScenario("[system]\nurdf = \"fifo.urdf\"\n", (d / "s.toml").string());
            }),
            (d / "s.toml").string() +
                ":2:8: system.urdf: fifo.urdf: is a pipe (FIFO), not a regular file; refusing "
                "to read it");
  fs::remove_all(d);
}

}  // namespace
}  // namespace spacearm::scenario
