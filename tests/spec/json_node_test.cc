// Tests for JsonNode (tsm/json/json_node.h): every accessor's complaint
// names the file and the JSON path, says what was expected and what was found.
#include "tsm/json/json_node.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace tsm {
namespace {

const nlohmann::json kDoc = nlohmann::json::parse(R"({
  "x": 1.5, "n": 3, "s": "text", "b": true, "z": null,
  "v": [1, 2], "o": {"inner": {"deep": 7}}, "long": [1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25]
})");

std::string Error(const std::function<void()>& f) {
  try {
    f();
  } catch (const SpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SpecError";
  return "";
}

TEST(JsonNode, ReadsValues) {
  const JsonNode root(kDoc, "f.json");
  EXPECT_EQ(root.At("x").Number(), 1.5);
  EXPECT_EQ(root.At("n").Integer(0, 10), 3);
  EXPECT_EQ(root.At("s").String(), "text");
  EXPECT_TRUE(root.At("b").Bool());
  EXPECT_EQ(root.At("s").Choice({"a", "text"}), "text");
  EXPECT_EQ(root.At("v").Numbers(), (std::vector<double>{1, 2}));
  EXPECT_EQ(root.At("o").At("inner").At("deep").path(), "/o/inner/deep");
  EXPECT_EQ(root.At("v").Element(1).path(), "/v/1");
  EXPECT_EQ(root.NumberOr("missing", 4.0), 4.0);
  EXPECT_EQ(root.NumberOr("x", 4.0), 1.5);
  EXPECT_FALSE(root.Find("missing"));
  EXPECT_TRUE(root.Find("x"));
  EXPECT_TRUE(root.Has("z"));
}

TEST(JsonNode, PerJointBroadcastsAScalar) {
  const JsonNode root(kDoc, "f.json");
  EXPECT_EQ(root.At("x").PerJoint(3), Vec::Constant(3, 1.5));
  Vec v(2);
  v << 1, 2;
  EXPECT_EQ(root.At("v").PerJoint(2), v);
  EXPECT_EQ(root.PerJointOr("missing", 2, 0.25), Vec::Constant(2, 0.25));
}

TEST(JsonNode, ErrorsNameFilePathExpectedAndFound) {
  const JsonNode root(kDoc, "f.json");
  EXPECT_EQ(Error([&] { root.At("s").Number(); }),
            "f.json: /s: expected a number, found the string \"text\"");
  EXPECT_EQ(Error([&] { root.At("x").String(); }), "f.json: /x: expected a string, found 1.5");
  EXPECT_EQ(Error([&] { root.At("z").Bool(); }), "f.json: /z: expected true or false, found null");
  EXPECT_EQ(Error([&] { root.At("o").Number(); }),
            "f.json: /o: expected a number, found an object");
  EXPECT_EQ(Error([&] { root.At("b").Number(); }),
            "f.json: /b: expected a number, found the boolean true");
  EXPECT_EQ(Error([&] { root.At("x").Integer(0, 10); }),
            "f.json: /x: expected an integer in [0, 10], found 1.5");
  EXPECT_EQ(Error([&] { root.At("n").Integer(5, 10); }),
            "f.json: /n: expected an integer in [5, 10], found 3");
  EXPECT_EQ(Error([&] {
              root.At("s").Choice({"a", "b"});
            }),
            "f.json: /s: expected one of \"a\" | \"b\", found the string \"text\"");
  EXPECT_EQ(Error([&] { root.At("v").PerJoint(3); }),
            "f.json: /v: expected 3 numbers (one per joint) or one number, found an array of 2 "
            "([1,2])");
  EXPECT_EQ(Error([&] { root.At("o").At("inner").At("nope"); }),
            "f.json: /o/inner/nope: missing required field \"nope\"");
  EXPECT_EQ(Error([&] { root.At("x").At("y"); }), "f.json: /x: expected an object, found 1.5");
  EXPECT_EQ(Error([&] { root.At("x").ArraySize(); }), "f.json: /x: expected an array, found 1.5");
  EXPECT_EQ(Error([&] { JsonNode(kDoc, "f.json").Fail("bad"); }), "f.json: /: bad");
  // Long values are shortened.
  const std::string m = Error([&] { root.At("long").PerJoint(2); });
  EXPECT_NE(m.find("an array of 25"), std::string::npos) << m;
  EXPECT_NE(m.find("..."), std::string::npos) << m;
  EXPECT_LT(m.size(), 200u) << m;
}

TEST(JsonNode, RequireKeysRejectsUnknownKeys) {
  const JsonNode root(kDoc, "f.json");
  EXPECT_NO_THROW(root.At("o").RequireKeys({"inner", "other"}));
  EXPECT_EQ(Error([&] {
              root.At("o").At("inner").RequireKeys({"dep", "deeper"});
            }),
            "f.json: /o/inner/deep: unknown key \"deep\" (allowed here: dep, deeper)");
  EXPECT_EQ(Error([&] { root.At("v").RequireKeys({"a"}); }),
            "f.json: /v: expected an object, found an array of 2 ([1,2])");
}

TEST(JsonNode, SpecErrorKeepsFileAndPath) {
  try {
    JsonNode(kDoc, "f.json").At("o").At("inner").At("deep").String();
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(e.file(), "f.json");
    EXPECT_EQ(e.json_path(), "/o/inner/deep");
  }
}

TEST(JsonNode, AtNodePointsAtTheMemberAnInvalidArgumentNames) {
  const JsonNode o = JsonNode(kDoc, "f.json").At("o");
  auto fail_with = [&](const JsonNode& node, const std::string& field) {
    return Error([&] { AtNode(node, [&] { throw InvalidArgument(field, "bad value"); }); });
  };
  EXPECT_EQ(fail_with(o, "inner[1]"), "f.json: /o/inner: inner[1]: bad value");
  EXPECT_EQ(fail_with(o, "o.inner.deep"), "f.json: /o/inner/deep: o.inner.deep: bad value");
  EXPECT_EQ(fail_with(o, "inner.missing"), "f.json: /o/inner: inner.missing: bad value");
  EXPECT_EQ(fail_with(o, "elsewhere"), "f.json: /o: elsewhere: bad value");
  EXPECT_EQ(fail_with(o, ""), "f.json: /o: : bad value");
  EXPECT_EQ(fail_with(JsonNode(kDoc, "f.json").At("x"), "x"), "f.json: /x: x: bad value");
  // Returns the value when nothing is thrown.
  EXPECT_EQ(AtNode(o, [] { return 42; }), 42);
}

}  // namespace
}  // namespace tsm
