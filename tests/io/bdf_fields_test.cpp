// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/bdf_fields.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <charconv>
#include <limits>
#include <ostream>
#include <random>
#include <string>

#include "kernel/error.h"

namespace vtm::io::detail {
namespace {

std::string exact(double v, std::size_t width) {
  const auto t = exact_real_text(v, width);
  return t ? std::string(t->view()) : std::string("<none>");
}

std::string text16(double v) { return std::string(real_text_16(v).view()); }

double bits_to_double(std::uint64_t bits) {
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

// Largest relative error that bdf_fields.h promises for |x| in this range.
double error_bound(double x) {
  const double a = std::fabs(x);
  if (a >= 1e-9 && a < 1e10) return 5e-12;
  if (a >= 1e-99 && a < 1e100) return 5e-11;
  return 5e-10;
}

// A real as sign, significant digits (no trailing zeros) and decimal exponent:
// d1.d2d3... * 10^exp10.
struct Digits {
  bool negative = false;
  std::string digits;
  int exp10 = 0;
  friend bool operator==(const Digits&, const Digits&) = default;
  friend std::ostream& operator<<(std::ostream& os, const Digits& d) {
    return os << (d.negative ? "-" : "") << d.digits << "e" << d.exp10;
  }
};

// x rounded to `significant` digits by to_chars (0: the shortest round-trip digits).
Digits to_chars_digits(double x, int significant) {
  char buf[64];
  const auto r = significant == 0 ? std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific)
                                  : std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific,
                                                  significant - 1);
  const std::string s(buf, r.ptr);
  Digits d;
  std::size_t i = 0;
  if (s[0] == '-') d.negative = true, i = 1;
  for (; s[i] != 'e'; ++i)
    if (s[i] != '.') d.digits += s[i];
  d.exp10 = std::stoi(s.substr(i + 1));
  while (d.digits.size() > 1 && d.digits.back() == '0') d.digits.pop_back();
  return d;
}

// The digits of a field text ("-12.5", ".25", "0.0625", "1.5-7", "2.25+12").
Digits text_digits(std::string_view t) {
  Digits d;
  if (t[0] == '-') d.negative = true, t.remove_prefix(1);
  const std::size_t e = t.find_first_of("+-", 1);
  const int exponent = e == std::string_view::npos ? 0 : std::stoi(std::string(t.substr(e)));
  const std::string_view mantissa = t.substr(0, e);
  const std::size_t point = mantissa.find('.');
  std::string all;
  for (char c : mantissa)
    if (c != '.') all += c;
  const std::size_t lead = std::min(all.find_first_not_of('0'), all.size() - 1);
  d.digits = all.substr(lead);
  while (d.digits.size() > 1 && d.digits.back() == '0') d.digits.pop_back();
  d.exp10 = static_cast<int>(point) - 1 - static_cast<int>(lead) + exponent;
  return d;
}

// Characters of the shortest of the three forms of bdf_fields.h for these digits.
std::size_t shortest_form(const Digits& d) {
  const int n = static_cast<int>(d.digits.size()), sign = d.negative ? 1 : 0;
  const int fixed = d.exp10 >= 0 ? sign + std::max(n, d.exp10 + 1) + 1 : sign + 1 + (-d.exp10 - 1 + n);
  const int a = std::abs(d.exp10), exponent = sign + n + 2 + (a >= 100 ? 3 : a >= 10 ? 2 : 1);
  return static_cast<std::size_t>(std::min(fixed, exponent));
}

}  // namespace

TEST_CASE("io/bdf_fields: the most readable exact form that fits", "[io][unit]") {
  CHECK(exact(0.0, 8) == "0.");
  CHECK(exact(-0.0, 8) == "-0.");
  CHECK(exact(1.0, 8) == "1.");
  CHECK(exact(-12.5, 8) == "-12.5");
  CHECK(exact(0.25, 8) == "0.25");
  CHECK(exact(100.0, 8) == "100.");
  CHECK(exact(210000.0, 8) == "210000.");
  CHECK(exact(0.1234567, 8) == ".1234567");   // "0.1234567" is 9 characters
  CHECK(exact(-0.0625, 6) == "-.0625");
  CHECK(exact(1.5e-7, 8) == "1.5-7");         // "0.00000015" does not fit
  CHECK(exact(-2.25e12, 8) == "-2.25+12");
  CHECK(exact(1e20, 8) == "1.+20");
  CHECK(exact(1e-20, 16) == "1.-20");
  CHECK(exact(5e-324, 8) == "5.-324");        // smallest subnormal
  CHECK(exact(12345678.0, 8) == "<none>");
  CHECK(exact(12345678.0, 16) == "12345678.");
  CHECK(exact(123456.789012345, 16) == "123456.789012345");
  CHECK(exact(0.1 + 0.2, 16) == "<none>");    // 0.30000000000000004: 17 digits
  CHECK_THROWS_AS(exact_real_text(std::nan(""), 8), ContractError);
  CHECK_THROWS_AS(exact_real_text(1.0, 17), ContractError);
}

TEST_CASE("io/bdf_fields: 16 characters round to the closest text", "[io][unit]") {
  CHECK(text16(0.1 + 0.2) == "0.3");  // 16 significant digits give 0.3000000000000000
  CHECK(text16(1.0 / 3.0) == ".333333333333333");
  CHECK(text16(-1.0 / 3.0) == "-.33333333333333");
  CHECK(text16(std::numeric_limits<double>::max()) == "1.7976931349+308");
  CHECK(text16(-std::numeric_limits<double>::min()) == "-2.225073859-308");
  CHECK(text16(123456.789012345) == "123456.789012345");
}

TEST_CASE("io/bdf_fields: parse_real reads every Nastran real syntax", "[io][unit]") {
  CHECK(parse_real("1.5") == 1.5);
  CHECK(parse_real("  -.5   ") == -0.5);
  CHECK(parse_real("7.") == 7.0);
  CHECK(parse_real("+7.") == 7.0);
  CHECK(parse_real("3") == 3.0);
  CHECK(parse_real("1.5E-7") == 1.5e-7);
  CHECK(parse_real("1.5e+7") == 1.5e7);
  CHECK(parse_real("1.5D-7") == 1.5e-7);
  CHECK(parse_real("1.5d7") == 1.5e7);
  CHECK(parse_real("1.5-7") == 1.5e-7);
  CHECK(parse_real("-1.5+7") == -1.5e7);
  CHECK(parse_real(".7+1") == 7.0);
  CHECK(parse_real("1.-20") == 1e-20);
  CHECK(parse_real("5.-324") == 5e-324);
  CHECK(std::signbit(*parse_real("-0.")));
  for (const char* bad : {"", "   ", "abc", "1.5x", "1..5", "--1.", "1.5E", "1.5-", "E5", ".",
                          "-", "inf", "nan", "-inf", "1.5 2", "1e999", "0x1p3", "1,5"}) {
    INFO("field '" << bad << "'");
    CHECK_FALSE(parse_real(bad).has_value());
  }
}

TEST_CASE("io/bdf_fields: parse_int", "[io][unit]") {
  CHECK(parse_int("  12 ") == 12);
  CHECK(parse_int("+7") == 7);
  CHECK(parse_int("-7") == -7);
  CHECK(parse_int("99999999") == 99999999);
  for (const char* bad : {"", "  ", "1.", "1 2", "x", "++1", "99999999999999999999"}) {
    INFO("field '" << bad << "'");
    CHECK_FALSE(parse_int(bad).has_value());
  }
}

TEST_CASE("io/bdf_fields: random doubles read back exactly or within the stated bound",
          "[io][property]") {
  const std::uint64_t seed = 20240611;
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  int exact_8 = 0, exact_16 = 0, rounded = 0;
  for (int i = 0; i < 200000; ++i) {
    // Random bit patterns cover every exponent; every 4th value is a short decimal instead.
    double x = bits_to_double(rng());
    if (i % 4 == 0) x = static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000) / 1000;
    if (!std::isfinite(x)) continue;
    INFO("x = " << std::hexfloat << x);
    if (const auto t8 = exact_real_text(x, 8)) {
      REQUIRE(t8->size() <= 8);
      REQUIRE(parse_real(t8->view()) == x);
      ++exact_8;
    }
    const FieldText t = real_text_16(x);
    REQUIRE(t.size() <= 16);
    const auto back = parse_real(t.view());
    REQUIRE(back.has_value());
    if (exact_real_text(x, 16)) {
      REQUIRE(*back == x);
      ++exact_16;
    } else {
      REQUIRE(std::fabs(*back - x) <= error_bound(x) * std::fabs(x));
      ++rounded;
    }
  }
  CHECK(exact_8 > 40000);  // the short decimals
  CHECK(exact_16 > 0);
  CHECK(rounded > 100000);  // random bit patterns need 17 digits
}

}  // namespace vtm::io::detail

namespace vtm::io::detail {

TEST_CASE("io/bdf_fields: 16-character texts carry to_chars' rounding to the most digits that fit",
          "[io][property]") {
  // Against to_chars' own rounding: the text's digits are x rounded to p digits, and no p' > p
  // gives other digits that fit. Random bit patterns, mesh-like coordinates, and decimals ending in 5 (the shortest
  // digits of x sit on a rounding midpoint) with their neighbouring doubles.
  const std::uint64_t seed = 20240612;
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  int rounded = 0, midpoints = 0;
  auto check = [&](double x) {
    if (!std::isfinite(x)) return;
    INFO("x = " << std::hexfloat << x);
    const FieldText t = real_text_16(x);
    const RealTexts both = real_texts(x);
    REQUIRE(both.large.view() == t.view());
    const auto t8 = exact_real_text(x, 8);
    REQUIRE(both.small.has_value() == t8.has_value());
    if (t8) REQUIRE(both.small->view() == t8->view());
    const WrittenReal w = written_real(x);
    REQUIRE(w.small == t8.has_value());
    const double back = *parse_real(t.view());
    REQUIRE((w.large == back && std::signbit(w.large) == std::signbit(back)));
    const Digits shortest = to_chars_digits(x, 0), got = text_digits(t.view());
    if (shortest_form(shortest) <= 16) {
      REQUIRE(got == shortest);
      return;
    }
    const int p = static_cast<int>(got.digits.size());
    REQUIRE(got == to_chars_digits(x, p));
    for (int q = p + 1; q < static_cast<int>(shortest.digits.size()); ++q) {
      INFO("q = " << q);
      const Digits more = to_chars_digits(x, q);
      REQUIRE((shortest_form(more) > 16 || more == got));  // equal: q rounds to trailing zeros
    }
    ++rounded;
    midpoints += shortest.digits.back() == '5';
  };
  for (int i = 0; i < 100000; ++i) {
    check(bits_to_double(rng()));
    check((static_cast<double>(rng() >> 11) / 9007199254740992.0 - 0.5) * 400);
    std::string m = std::to_string(1 + rng() % 9) + ".";
    for (int k = static_cast<int>(rng() % 16); k > 0; --k) m += static_cast<char>('0' + rng() % 10);
    m += "5e" + std::to_string(static_cast<int>(rng() % 41) - 20);
    double y = 0;
    std::from_chars(m.data(), m.data() + m.size(), y);
    for (double v : {y, -y, std::nextafter(y, 0.0), std::nextafter(y, 1e308)}) check(v);
  }
  CHECK(rounded > 200000);
  CHECK(midpoints > 1000);
}

}  // namespace vtm::io::detail
