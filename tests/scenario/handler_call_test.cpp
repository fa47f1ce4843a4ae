// The handler-call syntax of Table 3: what it accepts, what it refuses (and where), and that
// printing then parsing gives the same call.
#include <gtest/gtest.h>

#include "scenario/handler_call.hpp"

namespace midas::scenario {
namespace {

using Kind = Argument::Kind;

TEST(HandlerCall, ParsesTheSeedsCalls) {
  HandlerCall c = parse_handler_call("CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)");
  EXPECT_EQ(c.handler, "CommandGripperOpen");
  ASSERT_EQ(c.args.size(), 1u);
  EXPECT_EQ(c.args[0].name, "GripperAction");
  EXPECT_EQ(c.args[0].kind, Kind::Word);
  EXPECT_EQ(c.args[0].text, "SOPEN_GRIPPER_FULL");
  EXPECT_TRUE(c.result.empty());

  c = parse_handler_call("on_exit7(c3=$c3, c4=$c4)");
  ASSERT_EQ(c.args.size(), 2u);
  EXPECT_EQ(c.args[1].kind, Kind::Variable);
  EXPECT_EQ(c.args[1].text, "c4");

  c = parse_handler_call("on_entry1()");
  EXPECT_EQ(c.handler, "on_entry1");
  EXPECT_TRUE(c.args.empty());

  c = parse_handler_call(R"(displayMessage(Message="Object drop. Please Click on Arm Drop ", TYPE=$HIGH))");
  ASSERT_EQ(c.args.size(), 2u);
  EXPECT_EQ(std::get<std::string>(c.args[0].literal), "Object drop. Please Click on Arm Drop ");
  EXPECT_EQ(c.args[1].text, "HIGH");
}

TEST(HandlerCall, ParsesEveryKindOfValue) {
  HandlerCall c = parse_handler_call(
      R"(H(i=-42, big=9223372036854775807, t=true, f=false, s="a \"q\" \\ b\nc", v=(1, 2.5,-3e2), e=(), w=soda-can, x=$pi))");
  ASSERT_EQ(c.args.size(), 9u);
  EXPECT_EQ(std::get<std::int64_t>(c.args[0].literal), -42);
  EXPECT_EQ(std::get<std::int64_t>(c.args[1].literal), INT64_MAX);
  EXPECT_EQ(std::get<bool>(c.args[2].literal), true);
  EXPECT_EQ(std::get<bool>(c.args[3].literal), false);
  EXPECT_EQ(std::get<std::string>(c.args[4].literal), "a \"q\" \\ b\nc");
  EXPECT_EQ(std::get<Vector>(c.args[5].literal), (Vector{1, 2.5, -300}));
  EXPECT_TRUE(std::get<Vector>(c.args[6].literal).empty());
  EXPECT_EQ(c.args[7].kind, Kind::Word);
  EXPECT_EQ(c.args[7].text, "soda-can");
  EXPECT_EQ(c.args[8].kind, Kind::Variable);
}

TEST(HandlerCall, UpperCaseTrueIsAWord) {
  HandlerCall c = parse_handler_call("H(a=TRUE)");
  EXPECT_EQ(c.args[0].kind, Kind::Word);
  EXPECT_EQ(c.args[0].text, "TRUE");
}

TEST(HandlerCall, StoresItsResultIntoAVariable) {
  HandlerCall c = parse_handler_call("  $found = CommandCameraRecognize(Object=migralgine)  ");
  EXPECT_EQ(c.result, "found");
  EXPECT_EQ(c.handler, "CommandCameraRecognize");
  c = parse_handler_call("$x=F()");
  EXPECT_EQ(c.result, "x");
}

TEST(HandlerCall, BlanksAndLineBreaksAroundTokens) {
  HandlerCall c = parse_handler_call("\n  Move ( \n Target = pt2 ,\tSpeed= 20 )\n");
  EXPECT_EQ(c.handler, "Move");
  ASSERT_EQ(c.args.size(), 2u);
  EXPECT_EQ(c.args[1].name, "Speed");
}

TEST(HandlerCall, ParametersOnlyWhenAllowed) {
  EXPECT_THROW(parse_handler_call("Base(Target=?pt2)"), HandlerCallError);
  HandlerCall c = parse_handler_call("Base(Target=?pt2)", CallSyntax{true});
  EXPECT_EQ(c.args[0].kind, Kind::Word);
  EXPECT_EQ(c.args[0].text, "?pt2");
  EXPECT_EQ(print_handler_call(c), "Base(Target=?pt2)");
  c = parse_handler_call("Base(Flag=?true)", CallSyntax{true});  // found by fuzzing
  EXPECT_EQ(print_handler_call(c), "Base(Flag=?true)");
  EXPECT_EQ(parse_handler_call(print_handler_call(c), CallSyntax{true}), c);
}

struct Refusal {
  const char* text;
  std::size_t offset;
  const char* message;  // a part of the message
};

class HandlerCallRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(HandlerCallRefusal, SaysWhereAndWhat) {
  const Refusal& r = GetParam();
  try {
    parse_handler_call(r.text);
    FAIL() << "accepted: " << r.text;
  } catch (const HandlerCallError& e) {
    EXPECT_EQ(e.offset(), r.offset) << r.text << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(r.message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HandlerCallRefusal,
    ::testing::Values(Refusal{"", 0, "expected a handler name"}, Refusal{"   ", 3, "expected a handler name"},
                      Refusal{"9Lives()", 0, "expected a handler name"}, Refusal{"Open", 4, "expected '('"},
                      Refusal{"Open(", 5, "expected an argument name"},
                      Refusal{"Open(a)", 6, "expected '=' after the argument name a"},
                      Refusal{"Open(a=)", 7, "expected a value for the argument a"},
                      Refusal{"Open(a=1", 8, "expected ')' to close the call of Open"},
                      Refusal{"Open(a=1 b=2)", 9, "expected ',' or ')' after the argument a"},
                      Refusal{"Open(a=1, a=2)", 10, "argument a is given twice"},
                      Refusal{"Open(a=3.5)", 7, "3.5 is not an INTEGER"},
                      Refusal{"Open(a=99999999999999999999)", 7, "does not fit in a 64-bit INTEGER"},
                      Refusal{"Open(a=--1)", 7, "is not a number"},
                      Refusal{R"(Open(a="abc))", 7, "string not closed"},
                      Refusal{R"(Open(a="a\qb"))", 9, "unknown escape \\q"},
                      Refusal{"Open(a=(1,2)", 12, "expected ')' to close"},
                      Refusal{"Open(a=(1,,2))", 10, "expected a number in the vector"},
                      Refusal{"Open(a=(1,x))", 10, "expected a number in the vector"},
                      Refusal{"Open(a=(1 2))", 10, "expected ',' or ')' in the vector"},
                      Refusal{"Open(a=(1,2", 7, "vector not closed"},
                      Refusal{"Open(a=$)", 8, "expected a variable name after '$'"},
                      Refusal{"Open(a=$9)", 8, "expected a variable name after '$'"},
                      Refusal{"Open(a=?p)", 7, "expected a value"},
                      Refusal{"Open() extra", 7, "unexpected text after the call of Open"},
                      Refusal{"Open()()", 6, "unexpected text"},
                      Refusal{"$ = Open()", 1, "the name of the variable that receives the result"},
                      Refusal{"$r Open()", 3, "expected '=' after the result variable $r"},
                      Refusal{"$r = ", 5, "expected a handler name"}));

TEST(HandlerCall, LocatedErrorsPointIntoTheSource) {
  try {
    parse_handler_call_at("Open(\n  a=)", SourceLocation{"f.xml", 10, 20});
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const auto& where = e.diagnostics()[0].where;
    EXPECT_EQ(where.file, "f.xml");
    EXPECT_EQ(where.line, 11);
    EXPECT_EQ(where.column, 5);
  }
  HandlerCall c = parse_handler_call_at("  Open()", SourceLocation{"f.xml", 3, 7});
  EXPECT_EQ(c.where.line, 3);
  EXPECT_EQ(c.where.column, 9);
}

TEST(HandlerCall, PrintsCanonicallyAndReadsBack) {
  const char* texts[] = {
      "on_entry1()",
      "CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)",
      "on_exit7(c3=$c3, c4=$c4)",
      R"($r = H(i=-42, t=true, f=false, s="a \"q\" \\ b\nc\td", v=(11,22.5,-0.001), e=(), w=soda-can))",
  };
  for (const char* t : texts) {
    HandlerCall c = parse_handler_call(t);
    EXPECT_EQ(print_handler_call(c), t);
    EXPECT_EQ(parse_handler_call(print_handler_call(c)), c);
  }
  EXPECT_EQ(print_handler_call(parse_handler_call(" F ( a = 1 ,b=( 1 , 2 ) ) ")), "F(a=1, b=(1,2))");
}

TEST(HandlerCall, AWordThatCannotBeReadAsOneIsQuoted) {
  HandlerCall c;
  c.handler = "H";
  c.args.push_back(Argument{"a", Kind::Word, {}, "true"});
  c.args.push_back(Argument{"b", Kind::Word, {}, "two words"});
  EXPECT_EQ(print_handler_call(c), R"(H(a="true", b="two words"))");
}

TEST(HandlerCall, VectorNumbersReadBackExactly) {
  HandlerCall c;
  c.handler = "H";
  c.args.push_back(Argument{"v", Kind::Literal, Vector{0.1, 1.0 / 3.0, -2e-300, 1e300}, ""});
  EXPECT_EQ(parse_handler_call(print_handler_call(c)), c);
}

}  // namespace
}  // namespace midas::scenario
