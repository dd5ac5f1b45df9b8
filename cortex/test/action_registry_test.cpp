// Tests for cortex/src/action_registry.cpp.

#include "petrel/cortex/action_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace petrel::cortex {
namespace {

using testing::HasSubstr;

class Kick : public PrimitiveAction {
 public:
  void Start(ActionContext&) override { ++starts; }
  void Step(ActionContext&) override {}
  void Stop(ActionContext&) override {}
  int starts = 0;
};

TEST(ActionRegistryTest, CreatesActionsByName) {
  ActionRegistry dut;
  dut.Register<Kick>("Kick", "kicks the ball");
  int made = 0;
  dut.Register(ActionManifest{"SendFoulTaken", "tells the team", {"FoulTakenSent"}, {}}, [&made] {
    ++made;
    return std::make_unique<Kick>();
  });
  EXPECT_TRUE(dut.Contains("Kick"));
  EXPECT_NE(dut.Create("Kick"), nullptr);
  EXPECT_NE(dut.Create("SendFoulTaken"), dut.Create("SendFoulTaken"));  // a fresh one each time
  EXPECT_EQ(made, 2);
  const std::vector<ActionManifest> manifests = dut.manifests();
  ASSERT_EQ(manifests.size(), 2u);
  EXPECT_EQ(manifests[0].name, "Kick");
  EXPECT_EQ(manifests[0].description, "kicks the ball");
  EXPECT_EQ(manifests[1].events, std::vector<std::string>{"FoulTakenSent"});
  EXPECT_THAT([&] { dut.Create("Dribble"); }, testing::ThrowsMessage<std::out_of_range>(
                                                  HasSubstr("action [Dribble] is not registered")));
}

TEST(ActionRegistryTest, RefusesDuplicatesAndBadEntries) {
  ActionRegistry dut;
  dut.Register<Kick>("Move2Ball");
  EXPECT_THAT([&] { dut.Register<Kick>("Move2Ball"); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::StrEq("action [Move2Ball] already registered")));
  EXPECT_THROW(dut.Register("Null", PlainActionFactory()), std::invalid_argument);
  EXPECT_THROW(dut.Register(ActionManifest{"Null2", "", {}, {}}, ActionFactory()),
               std::invalid_argument);
  EXPECT_THROW(dut.Register<Kick>("bad name"), std::invalid_argument);
  dut.Register("Broken", [] { return std::unique_ptr<PrimitiveAction>(); });
  EXPECT_THROW(dut.Create("Broken"), std::runtime_error);
}

}  // namespace
}  // namespace petrel::cortex
