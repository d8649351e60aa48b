#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/common/json.h"

namespace fabricqa {

TEST(Json, RoundTripKeepsOrderAndTypes) {
  Json j = Json::MakeObject();
  j["zeta"] = 1;
  j["alpha"] = "text with \"quotes\" and \n newline";
  j["pi"] = 3.14159;
  j["flag"] = true;
  j["none"] = nullptr;
  j["list"] = std::vector<double>{1.5, -2, 3e-7};
  j["nested"]["value"] = 42;
  const std::string text = j.Dump(2);
  EXPECT_LT(text.find("zeta"), text.find("alpha"));
  const Json back = Json::Parse(text);
  EXPECT_EQ(back.At("zeta").AsInt(), 1);
  EXPECT_EQ(back.At("alpha").AsString(), "text with \"quotes\" and \n newline");
  EXPECT_DOUBLE_EQ(back.At("pi").AsDouble(), 3.14159);
  EXPECT_TRUE(back.At("flag").AsBool());
  EXPECT_TRUE(back.At("none").is_null());
  ASSERT_EQ(back.At("list").size(), 3u);
  EXPECT_DOUBLE_EQ(back.At("list")[2].AsDouble(), 3e-7);
  EXPECT_EQ(back.At("nested").At("value").AsInt(), 42);
  EXPECT_EQ(back.Dump(), Json::Parse(back.Dump()).Dump());
}

TEST(Json, NonFiniteNumbersBecomeNull) {
  Json j = Json::MakeObject();
  j["nan"] = std::nan("");
  j["inf"] = INFINITY;
  EXPECT_EQ(j.Dump(), "{\"nan\":null,\"inf\":null}");
}

TEST(Json, UnicodeEscapes) {
  const Json j = Json::Parse("\"\\u00e9\\u4e2d\\ud83d\\ude00\"");
  EXPECT_EQ(j.AsString(), "\xc3\xa9\xe4\xb8\xad\xf0\x9f\x98\x80");
}

TEST(Json, MalformedInputThrowsBadInputWithOffset) {
  for (const char* bad : {"{", "{\"a\" 1}", "[1,]", "tru", "\"open", "{\"a\":1}x", "01x"}) {
    try {
      Json::Parse(bad);
      FAIL() << "accepted " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput) << bad;
      EXPECT_NE(std::string(e.what()).find("offset"), std::string::npos) << bad;
    }
  }
}

TEST(Json, TypeMismatchNamesTypes) {
  const Json j = Json::Parse("{\"a\": \"x\"}");
  try {
    j.At("a").AsDouble();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("string"), std::string::npos);
  }
  EXPECT_THROW(j.At("missing"), Error);
}

}  // namespace fabricqa
