// Validation against a schema: each kind of mistake gives an InputError naming the list, the parameter, the
// problem and what is allowed; defaults are filled; ints are promoted to doubles.
#include <gtest/gtest.h>

#include <Teuchos_Array.hpp>

#include "core/Hotm_ParameterSchema.hpp"

namespace {

hotm::ParameterSchema testSchema() {
  hotm::ParameterSchema s("test");
  s.addDouble("Density", "Mass density.", "kg/m^3").isRequired().positive();
  s.addDouble("Fraction", 0.5, "A fraction.", "-").atLeast(0).atMost(1);
  s.addInt("Count", 3, "A count.").positive();
  s.addString("Scheme", "Implicit", "Scheme.").oneOf({"Implicit", "Explicit"});
  s.addDoubleArray("Center", {0, 0, 0}, "A point.", "m").lengthAtLeast(3);
  s.addBool("Flag", false, "A flag.");
  auto sub = std::make_shared<hotm::ParameterSchema>("sub");
  sub->addDouble("Tolerance", 1e-8, "Tolerance.", "-").positive();
  s.addSublist("Solver", sub);
  s.addPassThroughSublist("Belos", "passed to Belos");
  return s;
}

std::string failMessage(Teuchos::ParameterList p) {
  try {
    testSchema().validate(p, {"in.xml", {"HOTM", "Test"}});
  } catch (const hotm::InputError& e) {
    return e.what();
  }
  return "";
}

Teuchos::ParameterList good() {
  Teuchos::ParameterList p;
  p.set("Density", 1000.0);
  return p;
}

TEST(ParameterSchema, DefaultsFilledAndIntPromoted) {
  Teuchos::ParameterList p;
  p.set("Density", 1000);  // int in XML for a double parameter
  testSchema().validate(p, {"in.xml", {"HOTM"}});
  EXPECT_TRUE(p.isType<double>("Density"));
  EXPECT_DOUBLE_EQ(p.get<double>("Fraction"), 0.5);
  EXPECT_EQ(p.get<int>("Count"), 3);
  EXPECT_EQ(p.get<std::string>("Scheme"), "Implicit");
  EXPECT_EQ(p.get<Teuchos::Array<double>>("Center").size(), 3);
  EXPECT_DOUBLE_EQ(p.sublist("Solver").get<double>("Tolerance"), 1e-8);
}

TEST(ParameterSchema, UnknownParameterWithHint) {
  auto p = good();
  p.set("Densty", 3.0);
  const std::string m = failMessage(p);
  EXPECT_NE(m.find("in.xml"), std::string::npos) << m;
  EXPECT_NE(m.find("HOTM -> Test"), std::string::npos) << m;
  EXPECT_NE(m.find("parameter: Densty"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown parameter"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'Density'"), std::string::npos) << m;
}

TEST(ParameterSchema, MissingRequired) {
  Teuchos::ParameterList p;
  const std::string m = failMessage(p);
  EXPECT_NE(m.find("missing required parameter"), std::string::npos) << m;
  EXPECT_NE(m.find("kg/m^3"), std::string::npos) << m;
}

TEST(ParameterSchema, WrongType) {
  auto p = good();
  p.set("Count", 2.5);
  const std::string m = failMessage(p);
  EXPECT_NE(m.find("has type 'double' but must be 'int'"), std::string::npos) << m;
  auto q = good();
  q.set("Density", std::string("heavy"));
  EXPECT_NE(failMessage(q).find("has type 'string' but must be 'double'"), std::string::npos);
}

TEST(ParameterSchema, OutOfRange) {
  auto p = good();
  p.set("Density", -1.0);
  std::string m = failMessage(p);
  EXPECT_NE(m.find("value -1 is out of range"), std::string::npos) << m;
  EXPECT_NE(m.find("> 0"), std::string::npos) << m;
  auto q = good();
  q.set("Fraction", 1.5);
  EXPECT_NE(failMessage(q).find("in [0, 1]"), std::string::npos);
  auto r = good();
  r.set("Density", std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(failMessage(r).find("not a finite number"), std::string::npos);
}

TEST(ParameterSchema, StringNotAllowed) {
  auto p = good();
  p.set("Scheme", std::string("Explict"));
  const std::string m = failMessage(p);
  EXPECT_NE(m.find("'Explict' is not allowed"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'Explicit'"), std::string::npos) << m;
}

TEST(ParameterSchema, ArrayTooShort) {
  auto p = good();
  p.set("Center", Teuchos::Array<double>(2, 0.0));
  EXPECT_NE(failMessage(p).find("has 2 entries"), std::string::npos);
}

TEST(ParameterSchema, SublistsCheckedRecursivelyPassThroughNot) {
  auto p = good();
  p.sublist("Solver").set("Tolerance", -1.0);
  const std::string m = failMessage(p);
  EXPECT_NE(m.find("HOTM -> Test -> Solver"), std::string::npos) << m;
  auto q = good();
  q.sublist("Belos").set("Anything Belos Knows", 3);
  EXPECT_EQ(failMessage(q), "");
  auto r = good();
  r.sublist("Solverr");
  EXPECT_NE(failMessage(r).find("unknown sublist"), std::string::npos);
  auto s = good();
  s.set("Solver", 1.0);
  EXPECT_NE(failMessage(s).find("must be a sublist"), std::string::npos);
}

TEST(ParameterSchema, DescribeListsEverything) {
  const std::string d = testSchema().describe();
  for (const char* k : {"Density", "kg/m^3", "required", "Fraction", "Tolerance", "passed through"})
    EXPECT_NE(d.find(k), std::string::npos) << k;
}

// The defaults pass the same checks as written values, once all are filled: an extra check that compares a
// written value with a default catches a written value that does not fit the default.
TEST(ParameterSchema, ChecksRunOnDefaults) {
  hotm::ParameterSchema s("test");
  s.addDouble("Start", 0.0, "Start.", "s");
  s.addDouble("End", 1.0, "End.", "s").check = [](const Teuchos::ParameterList& l) {
    return l.get<double>("End") > l.get<double>("Start") ? std::string() : std::string("is not after Start");
  };
  Teuchos::ParameterList p;
  p.set("Start", 2.0);  // End defaults to 1: its check must run
  try {
    s.validate(p, {"in.xml", {"HOTM", "Test"}});
    FAIL() << "a default that contradicts a written value was accepted";
  } catch (const hotm::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("parameter: End"), std::string::npos) << m;
    EXPECT_NE(m.find("its default 1"), std::string::npos) << m;
    EXPECT_NE(m.find("is not after Start"), std::string::npos) << m;
  }
  Teuchos::ParameterList q;
  EXPECT_NO_THROW(s.validate(q, {"in.xml", {"HOTM", "Test"}}));
}

TEST(ParameterSchema, ParameterErrorCarriesTheParameter) {
  const hotm::ParameterError e("Points", "has 4 entries", "3 per probe");
  EXPECT_EQ(e.parameter(), "Points");
  EXPECT_EQ(e.problem(), "has 4 entries");
  EXPECT_EQ(std::string(e.what()), "'Points' has 4 entries");
}

}  // namespace
