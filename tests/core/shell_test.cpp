// Shell words, checked by the shell itself: each quoted word reads back as
// exactly the original string, quotes, spaces and $ included.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "parkstack/core/shell.hpp"

namespace {
std::string echoed(const std::string& word) {
  FILE* p = popen(("printf '%s' " + word).c_str(), "r");
  std::string out;
  char buf[256];
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  if (p) pclose(p);
  return out;
}
}  // namespace

TEST(Shell, QuotedWordsReadBackUnchanged) {
  for (const std::string s : {"plain", "two words", "it's", "$HOME", "a\"b", "'", "", "semi;colon", "back\\slash"})
    EXPECT_EQ(echoed(parkstack::core::shell_quoted(s)), s) << s;
}

TEST(Shell, PlainWordsStayAsTheyAre) {
  EXPECT_EQ(parkstack::core::shell_word("scenarios/tpcap/Case1.csv"), "scenarios/tpcap/Case1.csv");
  EXPECT_EQ(parkstack::core::shell_word("--width=640"), "--width=640");
  EXPECT_EQ(parkstack::core::shell_word("a b"), "'a b'");
  EXPECT_EQ(parkstack::core::shell_word(""), "''");
  for (const std::string s : {"it's", "x*y", "a|b"}) EXPECT_EQ(echoed(parkstack::core::shell_word(s)), s) << s;
}
