// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/bdf_fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include "kernel/error.h"

namespace vtm::io::detail {
namespace {

// value = (-1)^negative * d1.d2...dn * 10^exp10
struct Decimal {
  std::array<char, 24> digits{};
  int n = 0;
  int exp10 = 0;
  bool negative = false;
};

// Parses to_chars' scientific output: "-1.2345e-07", "5e+00".
Decimal decimal_from_scientific(const char* first, const char* last) {
  Decimal d;
  const char* p = first;
  if (*p == '-') {
    d.negative = true;
    ++p;
  }
  int n = 0;  // local: a store through the char array would make d.n reload every digit
  for (; p != last && *p != 'e'; ++p)
    if (*p != '.') d.digits[static_cast<std::size_t>(n++)] = *p;
  d.n = n;
  int e = 0;
  std::from_chars(p + 1 + (p[1] == '+' ? 1 : 0), last, e);
  d.exp10 = e;
  while (d.n > 1 && d.digits[d.n - 1] == '0') --d.n;  // rounded forms carry trailing zeros
  return d;
}

Decimal shortest(double value) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific);
  return decimal_from_scientific(buf, r.ptr);
}

// `d` (the shortest digits of x) rounded to `significant` < d.n digits: the digits of x itself
// rounded as to_chars rounds it, except where nullopt says to ask to_chars. No decimal of at
// most d.n digits lies strictly between x and d (it would be shorter than d, or as short and
// closer to x, and to_chars picks the shortest and then the closest), so no midpoint between
// two roundings does either, and x and d round alike unless d is such a midpoint itself: the
// dropped digits are exactly "5" (d has no trailing zeros).
std::optional<Decimal> rounded_digits(const Decimal& d, int significant) {
  const char first_dropped = d.digits[static_cast<std::size_t>(significant)];
  if (first_dropped == '5' && significant == d.n - 1) return std::nullopt;
  Decimal r = d;
  r.n = significant;
  if (first_dropped >= '5') {  // more than half an ulp of the last kept digit: round up
    int i = significant - 1;
    while (i >= 0 && r.digits[static_cast<std::size_t>(i)] == '9') r.digits[static_cast<std::size_t>(i--)] = '0';
    if (i >= 0) {
      ++r.digits[static_cast<std::size_t>(i)];
    } else {  // 9.99.. -> 10.0
      r.digits[0] = '1';
      r.n = 1;
      ++r.exp10;
    }
  }
  while (r.n > 1 && r.digits[static_cast<std::size_t>(r.n - 1)] == '0') --r.n;
  return r;
}

Decimal rounded(double value, int significant) {
  char buf[40];
  const auto r =
      std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific, significant - 1);
  return decimal_from_scientific(buf, r.ptr);
}

std::size_t fixed_size(const Decimal& d, bool leading_zero) {
  const std::size_t sign = d.negative ? 1 : 0;
  if (d.exp10 >= 0) return sign + static_cast<std::size_t>(std::max(d.n, d.exp10 + 1)) + 1;
  return sign + (leading_zero ? 1 : 0) + 1 + static_cast<std::size_t>(-d.exp10 - 1 + d.n);
}

std::string_view digits_of(const Decimal& d, int from) {
  if (from >= d.n) return {};
  return {d.digits.data() + from, static_cast<std::size_t>(d.n - from)};
}

FieldText fixed_text(const Decimal& d, bool leading_zero) {
  FieldText t;
  if (d.negative) t.push_back('-');
  if (d.exp10 >= 0) {
    const int whole = std::min(d.n, d.exp10 + 1);
    t.append(digits_of(d, 0).substr(0, static_cast<std::size_t>(whole)));
    for (int i = whole; i <= d.exp10; ++i) t.push_back('0');
    t.push_back('.');
    t.append(digits_of(d, d.exp10 + 1));
  } else {
    if (leading_zero) t.push_back('0');
    t.push_back('.');
    for (int i = 0; i < -d.exp10 - 1; ++i) t.push_back('0');
    t.append(digits_of(d, 0));
  }
  return t;
}

int decimal_width(int v) { return v >= 100 ? 3 : (v >= 10 ? 2 : 1); }

std::size_t exponent_size(const Decimal& d) {
  return (d.negative ? 1 : 0) + static_cast<std::size_t>(d.n) + 2 +
         static_cast<std::size_t>(decimal_width(std::abs(d.exp10)));
}

FieldText exponent_text(const Decimal& d) {
  FieldText t;
  if (d.negative) t.push_back('-');
  t.push_back(d.digits[0]);
  t.push_back('.');
  t.append(digits_of(d, 1));
  t.push_back(d.exp10 < 0 ? '-' : '+');
  char buf[4];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::abs(d.exp10));
  for (const char* p = buf; p != r.ptr; ++p) t.push_back(*p);
  return t;
}

bool fits(const Decimal& d, std::size_t width) {
  return fixed_size(d, true) <= width || fixed_size(d, false) <= width || exponent_size(d) <= width;
}

std::optional<FieldText> first_fitting(const Decimal& d, std::size_t width) {
  if (fixed_size(d, true) <= width) return fixed_text(d, true);
  if (fixed_size(d, false) <= width) return fixed_text(d, false);
  if (exponent_size(d) <= width) return exponent_text(d);
  return std::nullopt;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// A bounded text buffer for parse_real's normalised number.
struct NumberBuffer {
  std::array<char, 80> chars{};
  std::size_t size = 0;
  void push_back(char c) { chars[size++] = c; }
};

// Copies the digits at s[i..] into out; returns how many.
std::size_t copy_digits(std::string_view s, std::size_t& i, NumberBuffer& out) {
  const std::size_t start = i;
  while (i < s.size() && is_digit(s[i])) out.push_back(s[i++]);
  return i - start;
}

std::optional<double> to_double(const char* first, const char* last) {
  double value = 0;
  const auto r = std::from_chars(first, last, value);
  if (r.ec != std::errc() || r.ptr != last || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

std::optional<FieldText> exact_real_text(double value, std::size_t width) {
  VTM_REQUIRE(std::isfinite(value), "exact_real_text: value is not finite");
  VTM_REQUIRE(width >= 1 && width <= 16, "exact_real_text: width must be 1..16");
  return first_fitting(shortest(value), width);
}

namespace {

FieldText text_16(double value, const Decimal& d) {
  if (auto t = first_fitting(d, 16)) return *t;
  for (int p = d.n - 1; p >= 1; --p) {
    const auto r = rounded_digits(d, p);
    if (auto t = first_fitting(r ? *r : rounded(value, p), 16)) return *t;
  }
  VTM_REQUIRE(false, "real_text_16: no 16-character form");  // p = 1 always fits
  return {};
}

}  // namespace

FieldText real_text_16(double value) {
  VTM_REQUIRE(std::isfinite(value), "real_text_16: value is not finite");
  return text_16(value, shortest(value));
}

RealTexts real_texts(double value) {
  VTM_REQUIRE(std::isfinite(value), "real_texts: value is not finite");
  const Decimal d = shortest(value);
  return {first_fitting(d, 8), text_16(value, d)};
}

WrittenReal written_real(double value) {
  VTM_REQUIRE(std::isfinite(value), "written_real: value is not finite");
  const Decimal d = shortest(value);
  if (fits(d, 16)) return {fits(d, 8), value};
  return {false, *parse_real(text_16(value, d).view())};
}

std::string_view trim(std::string_view field) {
  const auto b = field.find_first_not_of(' ');
  if (b == std::string_view::npos) return {};
  const auto e = field.find_last_not_of(' ');
  return field.substr(b, e - b + 1);
}

std::optional<double> parse_real(std::string_view field) {
  const std::string_view s = trim(field);
  if (s.empty() || s.size() > 64) return std::nullopt;
  // Fast path: plain decimal syntax ("0.25", "-1.5e-7"); the first character rules out
  // from_chars' "inf" and "nan".
  if (is_digit(s[0]) || s[0] == '.' || s[0] == '-')
    if (auto v = to_double(s.data(), s.data() + s.size())) return v;
  NumberBuffer text;  // normalised to from_chars' syntax: [-]digits[.digits][e[-]digits]
  std::size_t i = 0;
  if (s[i] == '+' || s[i] == '-') {
    if (s[i] == '-') text.push_back('-');
    ++i;
  }
  std::size_t digits = copy_digits(s, i, text);
  if (i < s.size() && s[i] == '.') {
    text.push_back(s[i++]);
    digits += copy_digits(s, i, text);
  }
  if (digits == 0) return std::nullopt;
  if (i < s.size()) {
    const char c = s[i];
    if (c == 'E' || c == 'e' || c == 'D' || c == 'd') ++i;
    else if (c != '+' && c != '-') return std::nullopt;
    text.push_back('e');
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
      if (s[i] == '-') text.push_back('-');
      ++i;
    }
    if (copy_digits(s, i, text) == 0 || i != s.size()) return std::nullopt;
  }
  return to_double(text.chars.data(), text.chars.data() + text.size);
}

std::optional<std::int64_t> parse_int(std::string_view field) {
  std::string_view s = trim(field);
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty() || s[0] == '+') return std::nullopt;
  std::int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace vtm::io::detail
