// lib/message_text.h: what reaches a message is one line of well-formed UTF-8.
// Expected values are the byte classes of RFC 3629, section 4.
#include <gtest/gtest.h>

#include <string>

#include "lib/message_text.h"

namespace sn {
namespace {

TEST(Utf8, AcceptsWellFormedAndRefusesIllFormedSequences) {
  EXPECT_TRUE(IsValidUtf8("rad/s"));
  EXPECT_TRUE(IsValidUtf8("\xc2\xb0/s"));  // U+00B0 degree sign
  EXPECT_TRUE(
      IsValidUtf8("\xe2\x88\x9a"
                  "Hz"));                         // U+221A square root
  EXPECT_TRUE(IsValidUtf8("\xf0\x9f\x98\x80"));   // U+1F600
  EXPECT_FALSE(IsValidUtf8("\xc0,y,z"));          // C0 never occurs
  EXPECT_FALSE(IsValidUtf8("\xc1\xbf"));          // overlong
  EXPECT_FALSE(IsValidUtf8("\xe0\x80\xaf"));      // overlong 3-byte
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));      // surrogate U+D800
  EXPECT_FALSE(IsValidUtf8("\xf4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\xe2\x88"));          // truncated
  EXPECT_FALSE(IsValidUtf8("\xf4"));
}

TEST(EscapeControl, EscapesControlsAndIllFormedBytesAndKeepsUtf8) {
  EXPECT_EQ(EscapeControl("a\nb\tc\x01"), "a\\nb\\tc\\x01");
  EXPECT_EQ(EscapeControl("\xf4"), "\\xf4");
  EXPECT_EQ(EscapeControl("\xc0,y"), "\\xc0,y");
  EXPECT_EQ(EscapeControl("\xc2\xb0/s"), "\xc2\xb0/s");
  EXPECT_TRUE(IsValidUtf8(EscapeControl("\xff\xfe\xed\xa0\x80 ok")));
}

}  // namespace
}  // namespace sn
