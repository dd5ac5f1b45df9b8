// Tests for cortex/src/pnml_reader.cpp, pnml_iso_reader.cpp and pnml_pipe_reader.cpp.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/cortex/pnml.h"

namespace petrel::cortex {
namespace {

using testing::ElementsAre;
using testing::HasSubstr;

// ISO form with a namespace prefix, two pages (one nested), a reference
// place, and petrel's toolspecific GSPN attributes.
constexpr const char* kIsoNet = R"(<?xml version="1.0"?>
<p:pnml xmlns:p="http://www.pnml.org/version-2009/grammar/pnml">
  <p:net id="attack" type="http://www.pnml.org/version-2009/grammar/ptnet">
    <p:name><p:text>BehaviorBaseAttack</p:text></p:name>
    <p:page id="main">
      <p:place id="p1">
        <p:name><p:text>action.Move2Ball</p:text><p:graphics><p:offset x="-5" y="12.5"/></p:graphics></p:name>
        <p:graphics><p:position x="100" y="40"/></p:graphics>
        <p:initialMarking><p:text> 1 </p:text></p:initialMarking>
      </p:place>
      <p:transition id="t1">
        <p:name><p:text>T1</p:text></p:name>
        <p:graphics><p:position x="150" y="40"/></p:graphics>
        <p:toolspecific tool="petrel" version="1">
          <p:timed>true</p:timed><p:rate>min(#(action.Move2Ball), 3) * 0.5</p:rate>
          <p:infiniteServer>true</p:infiniteServer><p:priority>3</p:priority><p:weight>2.5</p:weight>
        </p:toolspecific>
      </p:transition>
      <p:arc id="a1" source="p1" target="t1">
        <p:inscription><p:text>1</p:text></p:inscription>
        <p:graphics><p:position x="120" y="30"/></p:graphics>
      </p:arc>
      <p:page id="sub">
        <p:place id="p2"><p:name><p:text>action.CatchBall</p:text></p:name></p:place>
        <p:referencePlace id="r1" ref="p1"/>
        <p:arc id="a2" source="t1" target="p2"><p:inscription><p:text>2</p:text></p:inscription></p:arc>
        <p:arc id="a3" source="r1" target="t1">
          <p:toolspecific tool="petrel" version="1"><p:type value="inhibitor"/></p:toolspecific>
          <p:inscription><p:text>4</p:text></p:inscription>
        </p:arc>
      </p:page>
    </p:page>
  </p:net>
</p:pnml>
)";

// PIPE2's dialect, as its editor saves it.
constexpr const char* kPipeNet = R"(<?xml version="1.0" encoding="ISO-8859-1"?>
<pnml>
<net id="Net-One" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="action.Stop">
<graphics><position x="135.0" y="180.0"/></graphics>
<name><value>action.Stop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
<initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
<capacity><value>0</value></capacity>
</place>
<place id="predicate.SeeBall">
<graphics><position x="60.0" y="60.0"/></graphics>
<name><value>predicate.SeeBall</value><graphics><offset x="-5.0" y="35.0"/></graphics></name>
<initialMarking><value>0</value></initialMarking>
<capacity><value>1</value></capacity>
</place>
<place id="predicate.NOT_SeeBall">
<graphics><position x="60.0" y="300.0"/></graphics>
<name><value>predicate.NOT_SeeBall</value></name>
<initialMarking><value>Default,1</value></initialMarking>
</place>
<transition id="T0">
<graphics><position x="255.0" y="180.0"/></graphics>
<name><value>T0</value><graphics><offset x="-5.0" y="35.0"/></graphics></name>
<orientation><value>90</value></orientation>
<rate><value>2.0</value></rate>
<timed><value>false</value></timed>
<infiniteServer><value>false</value></infiniteServer>
<priority><value>2</value></priority>
</transition>
<transition id="T1">
<graphics><position x="255.0" y="300.0"/></graphics>
<name><value>T1</value></name>
<rate><value>#(action.Stop)*1.5</value></rate>
<timed><value>true</value></timed>
<infiniteServer><value>true</value></infiniteServer>
<priority><value>1</value></priority>
</transition>
<arc id="action.Stop to T0" source="action.Stop" target="T0">
<graphics/>
<inscription><value>Default,1</value><graphics/></inscription>
<tagged><value>false</value></tagged>
<arcpath id="000" x="146" y="191" curvePoint="false"/>
<arcpath id="001" x="200" y="150" curvePoint="true"/>
<arcpath id="002" x="252" y="191" curvePoint="false"/>
<type value="normal"/>
</arc>
<arc id="predicate.SeeBall to T0" source="predicate.SeeBall" target="T0">
<inscription><value>Default,1</value></inscription><type value="normal"/>
</arc>
<arc id="T0 to predicate.SeeBall" source="T0" target="predicate.SeeBall">
<inscription><value>1</value></inscription><type value="normal"/>
</arc>
<arc id="predicate.NOT_SeeBall to T1" source="predicate.NOT_SeeBall" target="T1">
<inscription><value>Default,1</value></inscription><type value="inhibitor"/>
</arc>
</net>
</pnml>
)";

std::string ErrorsOf(const std::string& text, const PnmlReadOptions& options = {}) {
  try {
    ReadPnmlString(text, "bad.pnml", options);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "(loaded)";
}

// A minimal ISO net around @p body (line 1 is the xml header; body starts on line 4).
std::string Iso(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n"
         "<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">\n"
         "<net id=\"n\" type=\"http://www.pnml.org/version-2009/grammar/ptnet\"><page "
         "id=\"page\">\n" +
         body + "\n</page></net></pnml>\n";
}

TEST(PnmlReaderTest, ReadsIsoPagesReferencesAndToolData) {
  const PnmlDocument dut = ReadPnmlString(kIsoNet, "attack.pnml");
  EXPECT_EQ(dut.dialect, PnmlDialect::kIso);
  EXPECT_EQ(dut.file, "attack.pnml");
  const PetriNet& net = dut.net;
  EXPECT_EQ(net.id(), "attack");
  EXPECT_EQ(net.name(), "BehaviorBaseAttack");
  ASSERT_EQ(net.pages().size(), 2u);
  EXPECT_EQ(net.pages()[1].parent_id, "main");
  ASSERT_EQ(net.num_places(), 2);
  const Place& move = net.place(net.GetPlace("p1"));
  EXPECT_EQ(move.kind, PlaceKind::kAction);
  EXPECT_EQ(move.base_name, "Move2Ball");
  EXPECT_EQ(move.initial_tokens, 1);
  EXPECT_EQ(move.position, (Point{100, 40}));
  EXPECT_EQ(move.name_offset, (Point{-5, 12.5}));
  EXPECT_EQ(move.source_line, 6);
  EXPECT_EQ(net.place(net.GetPlace("p2")).page_id, "sub");
  const Transition& t = net.transition(net.GetTransition("t1"));
  EXPECT_TRUE(t.timed);
  EXPECT_TRUE(t.infinite_server);
  EXPECT_EQ(t.priority, 3);
  EXPECT_EQ(t.weight, 2.5);
  EXPECT_EQ(t.rate.text(), "min(#(action.Move2Ball), 3) * 0.5");
  Marking m = net.initial_marking();
  m[net.GetPlace("p1")] = 10;
  EXPECT_EQ(t.rate.Evaluate(m), 1.5);
  ASSERT_EQ(net.num_arcs(), 3);
  EXPECT_EQ(net.arc(ArcId(0)).waypoints.size(), 1u);
  EXPECT_EQ(net.arc(ArcId(1)).weight, 2);
  EXPECT_EQ(net.arc(ArcId(1)).direction, ArcDirection::kTransitionToPlace);
  const Arc& inhibitor = net.arc(ArcId(2));
  EXPECT_EQ(inhibitor.kind, ArcKind::kInhibitor);
  EXPECT_EQ(inhibitor.place, net.GetPlace("p1"));  // through the reference place
  EXPECT_EQ(inhibitor.weight, 4);
}

TEST(PnmlReaderTest, ReadsPipeValuesMarkingsRatesAndInhibitors) {
  const PnmlDocument dut = ReadPnmlString(kPipeNet, "stop.xml");
  EXPECT_EQ(dut.dialect, PnmlDialect::kPipe2);
  const PetriNet& net = dut.net;
  EXPECT_EQ(net.type(), "P/T net");
  ASSERT_EQ(net.num_places(), 3);
  EXPECT_EQ(net.place(net.GetPlace("action.Stop")).initial_tokens, 1);
  EXPECT_EQ(net.place(net.GetPlace("predicate.SeeBall")).capacity, 1);
  EXPECT_EQ(net.place(net.GetPlace("predicate.NOT_SeeBall")).initial_tokens, 1);
  EXPECT_EQ(net.place(net.GetPlace("predicate.NOT_SeeBall")).kind, PlaceKind::kNegatedPredicate);
  const Transition& t0 = net.transition(net.GetTransition("T0"));
  EXPECT_FALSE(t0.timed);
  EXPECT_EQ(t0.weight, 2.0);  // PIPE2 keeps an immediate weight in the rate field
  EXPECT_EQ(t0.priority, 2);
  EXPECT_EQ(t0.orientation, 90);
  const Transition& t1 = net.transition(net.GetTransition("T1"));
  EXPECT_TRUE(t1.timed);
  EXPECT_TRUE(t1.infinite_server);
  EXPECT_FALSE(t1.rate.is_constant());
  EXPECT_EQ(t1.rate.Evaluate(net.initial_marking()), 1.5);
  const Arc& first = net.arc(ArcId(0));
  ASSERT_TRUE(first.end_points.has_value());
  EXPECT_EQ(first.end_points->first, (Point{146, 191}));
  ASSERT_EQ(first.waypoints.size(), 1u);
  EXPECT_TRUE(first.waypoints[0].curve);
  EXPECT_EQ(net.arc(ArcId(3)).kind, ArcKind::kInhibitor);
}

TEST(PnmlReaderTest, ReportsMalformedXmlWithItsLine) {
  EXPECT_THAT(ErrorsOf("<pnml>\n<net id=\"x\">\n<place id=\"a\">\n</net>\n</pnml>"),
              HasSubstr("bad.pnml:"));
  EXPECT_THAT(ErrorsOf("<pnml>\n<net id=\"x\">\n<place id=\"a\">\n</net>\n</pnml>"),
              HasSubstr(": error: malformed XML"));
  EXPECT_EQ(ErrorsOf("<petri/>"), "bad.pnml:1: error: root element is <petri> (expected <pnml>)");
}

// Found by tests/fuzz (fuzz_pnml_*): tinyxml2 gives an empty document line 0.
TEST(PnmlReaderTest, AnEmptyDocumentIsReportedAtLineOne) {
  EXPECT_THAT(ErrorsOf(""), HasSubstr("bad.pnml:1: error: malformed XML"));
  EXPECT_THAT(ErrorsOf("  \n"), HasSubstr("bad.pnml:1: error: malformed XML"));
}

TEST(PnmlReaderTest, ReportsDanglingAndDuplicateIds) {
  EXPECT_EQ(ErrorsOf(Iso("<place id=\"a\"/>\n<transition id=\"t\"/>\n"
                         "<arc id=\"x\" source=\"a\" target=\"nowhere\"/>")),
            "bad.pnml:6: error: arc 'x': target 'nowhere' does not exist (expected the id of a "
            "place or transition of this net)");
  EXPECT_EQ(ErrorsOf(Iso("<place id=\"a\"/>\n<transition id=\"a\"/>")),
            "bad.pnml:5: error: duplicate id 'a' (first used at line 4) (expected ids unique in "
            "the file)");
  EXPECT_THAT(ErrorsOf(Iso("<place id=\"a\"/>\n<place id=\"b\"/>\n"
                           "<arc id=\"x\" source=\"a\" target=\"b\"/>")),
              HasSubstr("bad.pnml:6: error: arc 'x' joins two places"));
}

TEST(PnmlReaderTest, ReportsBadWeightsAndMarkings) {
  const std::string arcs = "<place id=\"a\"/>\n<transition id=\"t\"/>\n";
  EXPECT_EQ(ErrorsOf(Iso(arcs + "<arc id=\"x\" source=\"a\" target=\"t\"><inscription><text>-2"
                                "</text></inscription></arc>")),
            "bad.pnml:6: error: arc weight -2 is negative (expected an integer >= 1, written 3 or "
            "Default,3)");
  EXPECT_EQ(ErrorsOf(Iso(arcs + "<arc id=\"x\" source=\"a\" target=\"t\"><inscription><text>1.5"
                                "</text></inscription></arc>")),
            "bad.pnml:6: error: arc weight '1.5' is not an integer (expected an integer >= 1, "
            "written 3 or Default,3)");
  EXPECT_THAT(ErrorsOf(Iso(arcs + "<arc id=\"x\" source=\"a\" target=\"t\"><inscription><text>0"
                                  "</text></inscription></arc>")),
              HasSubstr("arc weight 0 is too small"));
  EXPECT_THAT(ErrorsOf(Iso("<place id=\"a\"><initialMarking><text>two</text></initialMarking>"
                           "</place>")),
              HasSubstr("bad.pnml:4: error: initial marking 'two' is not a number"));
  EXPECT_THAT(ErrorsOf(std::string(kPipeNet).replace(std::string(kPipeNet).find("Default,1"), 9,
                                                     "Default,1,Red,2")),
              HasSubstr("uses several token classes (expected a single token class)"));
}

TEST(PnmlReaderTest, ReportsTheThesisRules) {
  EXPECT_EQ(ErrorsOf(Iso("<place id=\"a\"><name><text>acton.Kick</text></name></place>")),
            "bad.pnml:4: error: unknown place prefix 'acton.' in label 'acton.Kick' (expected "
            "action.<Name>, role.<Name>, behavior.<Name>, macro.<Name>, predicate.<Name>, "
            "predicate.NOT_<Name>, or a label without prefix for a memory place)");
  EXPECT_EQ(ErrorsOf(Iso("<place id=\"p\"><name><text>predicate.SeeBall</text></name></place>")),
            "bad.pnml:4: error: predicate place 'predicate.SeeBall' has no twin (expected a place "
            "labelled 'predicate.NOT_SeeBall')");
  EXPECT_EQ(
      ErrorsOf(Iso("<place id=\"p\"><name><text>predicate.X</text></name></place>\n"
                   "<place id=\"n\"><name><text>predicate.NOT_X</text></name></place>\n"
                   "<transition id=\"t\"/>\n<arc id=\"a\" source=\"p\" target=\"t\"/>")),
      "bad.pnml:6: error: transition 't' consumes a token of predicate place 'predicate.X' "
      "without giving it back (expected an output arc t -> predicate.X of weight 1: predicate "
      "places are read-only for the net)");
  EXPECT_EQ(ErrorsOf(Iso("<place id=\"a\"/>\n<transition id=\"g\"><name><text>GOAL_REACHED</text>"
                         "</name></transition>\n<arc id=\"x\" source=\"a\" target=\"g\"/>")),
            "bad.pnml:5: error: transition 'GOAL_REACHED' has no macro input place (expected an "
            "arc from a 'macro.<Name>' place into it)");
  EXPECT_EQ(ErrorsOf(Iso("<place id=\"a\"/>\n<transition id=\"t\"><toolspecific tool=\"petrel\">"
                         "\n<rate>2 * (#(a) +</rate></toolspecific></transition>")),
            "bad.pnml:6: error: transition 't': rate expression '2 * (#(a) +': unexpected end at "
            "column 12 (expected a number, #(place), min, max or ()");
  EXPECT_THAT(ErrorsOf(Iso("<transition id=\"t\"><toolspecific tool=\"petrel\"><rate>#(nope)"
                           "</rate></toolspecific></transition>")),
              HasSubstr("unknown place 'nope'"));
}

TEST(PnmlReaderTest, ListsEveryProblemAtOnce) {
  const std::string errors =
      ErrorsOf(Iso("<place id=\"a\"><name><text>predicate.A</text></name></place>\n"
                   "<place id=\"b\"><name><text>macro.</text></name></place>\n"
                   "<transition id=\"t\"><name><text>signal.Go</text></name></transition>\n"
                   "<arc id=\"x\" source=\"t\" target=\"ghost\"/>"));
  EXPECT_THAT(errors, HasSubstr("bad.pnml:7: error: arc 'x': target 'ghost' does not exist"));
  // The structural errors are found before the rules are checked, so the
  // rules wait for the next run; what is reported is everything of its kind.
  EXPECT_EQ(std::count(errors.begin(), errors.end(), '\n'), 0);
  const std::string rules =
      ErrorsOf(Iso("<place id=\"a\"><name><text>predicate.A</text></name></place>\n"
                   "<place id=\"b\"><name><text>macro.</text></name></place>\n"
                   "<transition id=\"t\"><name><text>signal.Go</text></name></transition>"));
  EXPECT_THAT(rules, HasSubstr("bad.pnml:5: error: invalid name '' in place label 'macro.'"));
  EXPECT_THAT(rules, HasSubstr("bad.pnml:6: error: unknown transition prefix 'signal.'"));
  EXPECT_THAT(rules, HasSubstr("bad.pnml:4: error: predicate place 'predicate.A' has no twin"));
}

TEST(PnmlReaderTest, PlainNetsLoadWithoutTheRules) {
  PnmlReadOptions options;
  options.validate = false;
  const PnmlDocument dut =
      ReadPnmlString(Iso("<place id=\"p\"><name><text>predicate.Alone</text></name></place>"),
                     "plain.pnml", options);
  EXPECT_EQ(dut.net.num_places(), 1);
}

TEST(PnmlReaderTest, RefusesUnsupportedNetTypes) {
  EXPECT_THAT(
      ErrorsOf("<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">\n"
               "<net id=\"n\" type=\"http://www.pnml.org/version-2009/grammar/symmetricnet\">"
               "<page id=\"p\"/></net></pnml>"),
      HasSubstr("bad.pnml:2: error: unsupported net type"));
}

TEST(PnmlReaderTest, ReportsAMissingFile) {
  EXPECT_THAT([] { ReadPnmlFile("/nonexistent/net.pnml"); },
              testing::ThrowsMessage<LoadError>(
                  HasSubstr("/nonexistent/net.pnml: error: cannot open file")));
}

TEST(PnmlReaderTest, WarnsAboutStructuralConflicts) {
  const PnmlDocument dut = ReadPnmlString(
      Iso("<place id=\"a\"/>\n<place id=\"b\"/>\n<place id=\"c\"/>\n"
          "<transition id=\"T1\"/>\n<transition id=\"T2\"/>\n"
          "<arc id=\"x\" source=\"a\" target=\"T1\"/><arc id=\"y\" source=\"a\" target=\"T2\"/>\n"
          "<arc id=\"z\" source=\"T1\" target=\"b\"/><arc id=\"w\" source=\"T2\" target=\"c\"/>"),
      "conflict.pnml");
  ASSERT_EQ(dut.warnings.size(), 1u);
  EXPECT_EQ(dut.warnings[0].ToString(),
            "conflict.pnml:8: warning: structural conflict: 'T1' and 'T2' both consume from 'a' "
            "and may be enabled together; 'T1' fires first (expected complementary predicates (X "
            "/ NOT_X) or distinct priorities to make the choice explicit)");
}

}  // namespace
}  // namespace petrel::cortex
