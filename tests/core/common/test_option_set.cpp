#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/common/option_set.h"

namespace fabricqa {

TEST(OptionSet, ParsesValidatesAndNamesFlags) {
  double window_mm = 2.5;
  int levels = 5;
  bool fast = false;
  std::string method = "proposed";
  OptionSet set("test");
  set.Add("window_mm", &window_mm, "window", 0.1, 10);
  set.Add("levels", &levels, "levels", 1, 8);
  set.Add("fast", &fast, "fast");
  set.Add("method", &method, "method", {"proposed", "integer"});

  set.Set("window-mm", "3.5");
  EXPECT_DOUBLE_EQ(window_mm, 3.5);
  set.Set("levels", "3");
  EXPECT_EQ(levels, 3);
  set.Set("fast", "yes");
  EXPECT_TRUE(fast);
  set.Set("method", "integer");
  EXPECT_EQ(method, "integer");
  EXPECT_EQ(set.Get("window_mm"), "3.5");
  EXPECT_EQ(OptionSet::FlagName("window_mm"), "--window-mm");

  EXPECT_THROW(set.Set("window_mm", "11"), Error);
  EXPECT_THROW(set.Set("window_mm", "abc"), Error);
  EXPECT_THROW(set.Set("levels", "2.5"), Error);
  EXPECT_THROW(set.Set("method", "magic"), Error);
  EXPECT_THROW(set.Set("nope", "1"), Error);
  try {
    set.Set("levels", "9");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_NE(std::string(e.what()).find("--levels"), std::string::npos);
  }
  EXPECT_NE(set.HelpText().find("(default 2.5)"), std::string::npos);
}

}  // namespace fabricqa

namespace fabricqa {

TEST(OptionSet, DescribingANameTwiceIsABug) {
  double a = 1, b = 2;
  OptionSet set;
  set.Add("spacing_mm", &a, "a", 0, 10);
  EXPECT_THROW(set.Add("spacing_mm", &b, "b", 0, 10), Error);
}

}  // namespace fabricqa
