// The handler registry: signatures deduced from lambdas, defaults, and refusals at registration.
#include <gtest/gtest.h>

#include "exec/registry.hpp"

namespace {

using midas::exec::CallContext;
using midas::exec::HandlerRegistry;
using midas::exec::HandlerSpec;
using midas::exec::signature_text;
using midas::scenario::Value;
using midas::scenario::Vector;

TEST(Registry, DeducesTheSignatureFromTheLambda) {
  HandlerRegistry r;
  r.add("MoveBase", {"x", "y", {"speed", Value(std::int64_t{300})}},
        [](CallContext&, std::int64_t, std::int64_t, std::int64_t) {});
  r.add("Near", {"pose", "tolerance"}, [](const Vector&, int) { return true; });
  r.add("Name", {"flag"}, [](bool) { return std::string("x"); });
  r.add("Echo", {"text"}, [](std::string_view t) { return t; });
  ASSERT_NE(r.find("MoveBase"), nullptr);
  EXPECT_EQ(signature_text(*r.find("MoveBase")), "MoveBase(x: INTEGER, y: INTEGER, speed: INTEGER = 300)");
  EXPECT_EQ(signature_text(*r.find("Near")), "Near(pose: VECTOR, tolerance: INTEGER) -> BOOLEAN");
  EXPECT_EQ(signature_text(*r.find("Name")), "Name(flag: BOOLEAN) -> STRING");
  EXPECT_EQ(signature_text(*r.find("Echo")), "Echo(text: STRING) -> STRING");
  EXPECT_EQ(r.find("Nothing"), nullptr);
}

TEST(Registry, WordsAreListedInTheSignature) {
  HandlerRegistry r;
  r.add("CommandGripperOpen", {midas::exec::ParamName("GripperAction").one_of({"SOPEN_GRIPPER_FULL", "SOPEN_HALF"})},
        [](const std::string&) {});
  EXPECT_EQ(signature_text(*r.find("CommandGripperOpen")),
            "CommandGripperOpen(GripperAction: STRING {SOPEN_GRIPPER_FULL|SOPEN_HALF})");
}

TEST(Registry, RefusesDuplicatesAndMalformedSignatures) {
  HandlerRegistry r;
  r.add("A", {}, [] {});
  EXPECT_THROW(r.add("A", {}, [] {}), std::invalid_argument);
  EXPECT_THROW(r.add("B", {"x"}, [] {}), std::invalid_argument);            // one name, no parameter
  EXPECT_THROW(r.add("C", {"x", "x"}, [](int, int) {}), std::invalid_argument);  // repeated name
  EXPECT_THROW(r.add("D", {{"x", Value(true)}}, [](int) {}), std::invalid_argument);  // default of another type
  EXPECT_THROW(r.add("E(", {}, [] {}), std::invalid_argument);               // not callable by name
  EXPECT_THROW(r.add(HandlerSpec{"F", {}, std::nullopt, "", nullptr}), std::invalid_argument);  // no function
  EXPECT_THROW(r.add(HandlerSpec{"G", {}, midas::exec::TypeSpec::same_as(0), "", [](CallContext&) {}}),
               std::invalid_argument);  // result typed after a parameter that does not exist
  EXPECT_EQ(r.size(), 1u);
}

TEST(Registry, SuggestsNamesCloseToATypo) {
  HandlerRegistry r = HandlerRegistry::with_builtins();
  auto near = r.similar("DisplayMesage");
  ASSERT_FALSE(near.empty());
  EXPECT_EQ(near.front(), "DisplayMessage");
  EXPECT_TRUE(r.similar("CompletelyUnrelatedName").empty());
}

TEST(Registry, BuiltinsAreThere) {
  HandlerRegistry r = HandlerRegistry::with_builtins();
  for (const char* name : {"DisplayMessage", "displayMessage", "Log", "Set", "Add", "Subtract", "Multiply", "Divide",
                           "Equal", "Less", "Not", "True", "WaitFor", "ElapsedInState", "RaiseEvent",
                           "DisplayAgentStatus"})
    EXPECT_NE(r.find(name), nullptr) << name;
  EXPECT_EQ(signature_text(*r.find("Set")), "Set(Value: ANY) -> type of Value");
  EXPECT_EQ(signature_text(*r.find("WaitFor")), "WaitFor(Milliseconds: INTEGER) -> BOOLEAN");
}

}  // namespace
