// SPDX-License-Identifier: AGPL-3.0-or-later
/// The text of single Nastran fields: reals written without losing precision where they fit,
/// and the real and integer syntaxes that read_bdf accepts. Internal to io/.
///
/// Real text (std::to_chars digits, so independent of the locale and deterministic):
///  1. the shortest decimal digits that read back as the same double (to_chars, scientific);
///  2. from them the first form that fits the field:
///       fixed                 "0.25"  "-12.5"  "100."  "0."
///       fixed, no leading 0   ".25"   "-.0625"
///       Nastran exponent      "1.5-7" "-2.25+12" "1.+20"   (no 'E': one character shorter)
///     Every form has a decimal point, as Nastran requires of reals.
///  3. real_text_16 only: when no exact form fits 16 characters (17 significant digits, or an
///     exponent of 3 digits with many digits), the value rounded to the largest number of
///     significant digits p whose text fits. Relative error <= 0.5 * 10^(1-p):
///       p >= 12 for 1e-9 <= |x| < 1e10        -> <= 5e-12
///       p >= 11 for 1e-99 <= |x| < 1e100      -> <= 5e-11
///       p >= 10 otherwise (incl. subnormals)  -> <= 5e-10
///     e.g. 1/3 -> ".333333333333333" (error 1e-15 relative), 0.1 + 0.2 -> "0.3".
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

namespace vtm::io::detail {

/// The text of one field, at most 16 characters.
class FieldText {
 public:
  std::string_view view() const { return {chars_.data(), size_}; }
  std::size_t size() const { return size_; }
  void push_back(char c) { chars_[size_++] = c; }
  /// Pre: size() + s.size() <= 16.
  void append(std::string_view s) {
    std::memcpy(chars_.data() + size_, s.data(), s.size());
    size_ = static_cast<std::uint8_t>(size_ + s.size());
  }

 private:
  std::array<char, 16> chars_{};
  std::uint8_t size_ = 0;
};

/// The first form (list above) of the shortest round-trip digits of `value` that has at most
/// `width` characters, or nullopt if none does.
/// Pre: value is finite; 1 <= width <= 16.
std::optional<FieldText> exact_real_text(double value, std::size_t width);

/// exact_real_text(value, 16) if there is one, else the closest text of at most 16 characters
/// (step 3 above). Pre: value is finite.
FieldText real_text_16(double value);

/// exact_real_text(value, 8) and real_text_16(value) from one conversion to digits (a card
/// that is large field when one of its reals does not fit 8 characters needs both).
/// Pre: value is finite.
struct RealTexts {
  std::optional<FieldText> small;  // exact, at most 8 characters
  FieldText large;                 // at most 16 characters
};
RealTexts real_texts(double value);

/// What a reader of a GRID field gets back, without building the texts: `small` is
/// exact_real_text(value, 8).has_value(), `large` is parse_real(real_text_16(value)) — `value`
/// itself when an exact form fits 16 characters (shortest round-trip digits read back as the
/// same double), else the rounded text read back. Pre: value is finite.
struct WrittenReal {
  bool small;
  double large;
};
WrittenReal written_real(double value);

/// Blank-trimmed field text ("  12 " -> "12").
std::string_view trim(std::string_view field);

/// A Nastran real, blanks around it allowed: "1.5", "-.5", "7.", "1.5E-7", "1.5e+7", "1.5D-7",
/// "1.5-7", "1.5+7", and a plain integer ("3"). nullopt for anything else, blank included, and
/// for a value out of the range of double. Correctly rounded (std::from_chars).
std::optional<double> parse_real(std::string_view field);

/// An integer, blanks around it allowed ("+7" and "-7" too); nullopt if blank or not an
/// integer that fits in 64 bits.
std::optional<std::int64_t> parse_int(std::string_view field);

}  // namespace vtm::io::detail
