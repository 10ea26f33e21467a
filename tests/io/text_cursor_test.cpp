// Tests of TextCursor, the tokenizer the text readers share: its fast paths for plain integers and decimals
// must give exactly what std::from_chars gives (the reference here), fail with the same messages where it
// fails, and leave the cursor at the same place and line, whatever follows the token.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "io/text_cursor.h"

namespace hexdual {
namespace {

using detail::TextCursor;

// What follows a token: the end of the text, line ends, a blank, a '#' comment, a long next token (so that
// 8 bytes can be read past the token, as the fast path does).
const std::vector<std::string> followers = {"", "\n", "\r\n", " ", "\t\f\v", "#c\n", "# 12\n", " 123456789012\n"};

// The expected outcome of reading `token`, from std::from_chars, in the words the readers have always used.
struct Expected {
  bool ok = false;
  std::string message;  // when not ok
};

// A token as the messages show it: bytes outside printable ASCII as '?' (none of these tokens is long).
std::string shown(std::string_view token) {
  std::string out;
  for (const char c : token) out += (c >= 32 && c < 127) ? c : '?';
  return out;
}

std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
  return token;
}

// What TextCursor::read_integer (Number integral) or read_double must report for `token`, by std::from_chars.
template <class Number>
Expected expected_number(std::string_view token, Number& value) {
  const std::string_view digits = without_plus(token);
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) return {false, "a number '" + shown(digits) + "' is out of range"};
  const std::string kind = std::is_integral_v<Number> ? "an integer" : "a number";
  if (error != std::errc() || end != digits.data() + digits.size())
    return {false, "expected a number (" + kind + "), found '" + shown(digits) + "'"};
  if constexpr (std::is_floating_point_v<Number>)
    if (!std::isfinite(value)) return {false, "a number is not finite ('" + shown(digits) + "')"};
  return {true, ""};
}

// Reads `token` on line 2 (after a first line and a blank) followed by each follower, then the next token.
template <class Read, class Reference, class Same>
void check_token(const std::string& token, Read read, Reference reference, Same same) {
  for (const std::string& follower : followers) {
    const std::string text = "first\n " + token + follower + (follower.empty() ? "" : "next");
    SCOPED_TRACE("text '" + text + "'");
    const std::string source = "t";
    const ReadOptions options;
    TextCursor cursor(text, source, options, '#');
    ASSERT_EQ(cursor.next_token(), "first");
    const auto expected = reference(token);
    try {
      const auto value = read(cursor);
      ASSERT_TRUE(expected.first.ok) << "read a value where from_chars fails: " << expected.first.message;
      EXPECT_TRUE(same(value, expected.second));
    } catch (const ParseError& error) {
      ASSERT_FALSE(expected.first.ok) << "failed where from_chars reads it: " << error.what();
      EXPECT_EQ(error.line(), 2u);
      EXPECT_EQ(error.message(), expected.first.message);
      continue;
    }
    EXPECT_EQ(cursor.line(), 2u);
    if (follower.empty()) {
      EXPECT_TRUE(cursor.at_end());
    } else {
      const bool long_next = follower == " 123456789012\n";  // the next token is still on line 2
      EXPECT_EQ(cursor.next_token(), long_next ? "123456789012" : "next");
      const auto line_ends = static_cast<std::size_t>(std::count(follower.begin(), follower.end(), '\n'));
      EXPECT_EQ(cursor.line(), 2u + (long_next ? 0 : line_ends));
    }
  }
}

template <class Int>
void check_integer(const std::string& token) {
  SCOPED_TRACE(token);
  check_token(
      token, [](TextCursor& cursor) { return cursor.read_integer<Int>("a number"); },
      [](const std::string& t) {
        Int value{};
        const Expected expected = expected_number<Int>(t, value);
        return std::pair{expected, value};
      },
      [](Int a, Int b) { return a == b; });
}

void check_double(const std::string& token) {
  SCOPED_TRACE(token);
  check_token(
      token, [](TextCursor& cursor) { return cursor.read_double("a number"); },
      [](const std::string& t) {
        double value = 0;
        const Expected expected = expected_number(t, value);
        return std::pair{expected, value};
      },
      // Bit for bit: -0 and 0 differ.
      [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; });
}

const std::vector<std::string> integer_tokens = {
    "0", "7", "-0", "+0", "+7", "-7", "+", "-", "+-5", "-+5", "++5", "--5", "007", "-007",
    "00000000000000000000000042",  // 26 characters, value 42
    "1234567", "12345678", "123456789", "1234567890123456789", "12345678901234567890",
    "99999999999999999999",        // 20 digits
    "2147483647", "2147483648", "-2147483648", "-2147483649", "4294967295", "4294967296",
    "9223372036854775807", "9223372036854775808", "-9223372036854775808", "-9223372036854775809",
    "18446744073709551615", "18446744073709551616", "12a", "1234567a", "12345678a", "a12", "1.5", "1e3",
    "0x10", "1,2", "\x01" "5", "5\x7f", "9\xff"};

TEST(TextCursor, IntegersReadAsFromCharsReadsThem) {
  for (const std::string& token : integer_tokens) {
    check_integer<int>(token);
    check_integer<std::int64_t>(token);
    check_integer<std::uint64_t>(token);
    check_integer<std::uint32_t>(token);
  }
}

TEST(TextCursor, DecimalsReadAsFromCharsReadsThem) {
  const std::vector<std::string> tokens = {
      "0.5", "-0.5", "+0.5", "-0", "-0.0", "+0", "1.", ".5", "-.5", "1.5e3", "1e5", "1E-5", "1.5.5", "1..5",
      "0.1", "0.30000000000000004", "3.14159265358979", "1234567.1234567", "0.0000000000000000001",
      "1.00000000000000000001", "1234567890123456789.5", "9007199254740992", "9007199254740993",
      "9007199254740993.0", "900719925474099.3", "123456789012345678", "nan", "-nan", "inf", "-inf",
      "infinity", "1e400", "-1e400", "1e-400", "12a", "1.5a", "1.a", "0x1p3", "1,5"};
  for (const std::string& token : tokens) check_double(token);
  for (const std::string& token : integer_tokens) check_double(token);
}

// Many random plain tokens: all lengths up to 22 digits, a sign, a point anywhere, leading zeros.
TEST(TextCursor, RandomPlainNumbersReadAsFromCharsReadsThem) {
  std::mt19937_64 random(20261214);
  const std::string signs[] = {"", "-", "+", "+-"};
  for (int i = 0; i < 3000; ++i) {
    const int length = 1 + static_cast<int>(random() % 22);
    std::string digits;
    for (int d = 0; d < length; ++d) digits += static_cast<char>('0' + random() % (random() % 3 == 0 ? 2 : 10));
    std::string token = signs[random() % 4] + digits;
    check_integer<int>(token);
    check_integer<std::int64_t>(token);
    check_integer<std::uint64_t>(token);
    if (length > 1) token.insert(token.size() - 1 - random() % static_cast<unsigned>(length - 1), ".");
    check_double(token);
  }
}

TEST(TextCursor, CountsLinesAcrossBlanksCommentsAndCrLf) {
  const std::string text = "1 # one\r\n\r\n  2\t#\n#\n3\r\n4";
  const std::string source = "t";
  const ReadOptions options;
  TextCursor cursor(text, source, options, '#');
  EXPECT_EQ(cursor.read_integer<int>("a"), 1);
  EXPECT_EQ(cursor.line(), 1u);
  EXPECT_EQ(cursor.read_integer<int>("a"), 2);
  EXPECT_EQ(cursor.line(), 3u);
  EXPECT_EQ(cursor.read_double("a"), 3.0);
  EXPECT_EQ(cursor.line(), 5u);
  EXPECT_EQ(cursor.read_integer<int>("a"), 4);
  EXPECT_EQ(cursor.line(), 6u);
  EXPECT_TRUE(cursor.at_end());
  try {
    (void)cursor.read_integer<int>("the last number");
    ADD_FAILURE() << "read past the end";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.line(), 6u);
    EXPECT_EQ(error.message(), "unexpected end of file, expected the last number");
  }
}

// Without a comment character, '#' is part of a token: "12#" is not a number.
TEST(TextCursor, HashIsPartOfATokenWithoutACommentCharacter) {
  const std::string text = "12#c 5";
  const std::string source = "t";
  const ReadOptions options;
  TextCursor cursor(text, source, options);
  try {
    (void)cursor.read_integer<int>("a count");
    ADD_FAILURE() << "read '12#c' as a number";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.message(), "expected a count (an integer), found '12#c'");
  }
}

// Progress is reported by bytes consumed, at most about once per hundredth of the text, and ends at 1.
TEST(TextCursor, ReportsProgressByBytes) {
  std::string text;
  for (int i = 0; i < 1000; ++i) text += std::to_string(i) + (i % 10 == 9 ? "\n" : " ");
  const std::string source = "t";
  std::vector<double> reports;
  ReadOptions options;
  options.progress = [&](double fraction) { reports.push_back(fraction); };
  TextCursor cursor(text, source, options);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(cursor.read_integer<int>("n"), i);
  cursor.finish_progress();
  ASSERT_GE(reports.size(), 50u);
  EXPECT_LE(reports.size(), 102u);
  EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
  EXPECT_EQ(reports.back(), 1.0);
}

}  // namespace
}  // namespace hexdual
