// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/scad_params.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <system_error>

#include "io/read_input_file.h"

namespace vtm::io {
namespace {

enum class Tok { Ident, Number, String, Punct, Path, LineComment, BlockComment };

struct Token {
  Tok kind;
  std::string_view text;           // for comments: the content without the comment markers
  std::size_t begin = 0, end = 0;  // byte offsets of the whole token in the source
  int line = 0;                    // line of the first character
  int end_line = 0;                // line of the last character
  bool first_on_line = false;      // nothing but blanks before it on its line
};

bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '$';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (is_blank(s.front()) || s.front() == '\n')) s.remove_prefix(1);
  while (!s.empty() && (is_blank(s.back()) || s.back() == '\n')) s.remove_suffix(1);
  return s;
}

// Splits OpenSCAD source into tokens, comments included. Never fails: an unterminated
// string or comment runs to the end of the text.
class Lexer {
 public:
  explicit Lexer(std::string_view src) : src_(src) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    bool after_include = false;  // the previous code token was `include` or `use`
    while (skip_blanks(), pos_ < src_.size()) {
      Token t = next(after_include);
      if (t.kind != Tok::LineComment && t.kind != Tok::BlockComment) {
        after_include = t.kind == Tok::Ident && (t.text == "include" || t.text == "use");
      }
      out.push_back(t);
    }
    return out;
  }

 private:
  void skip_blanks() {
    while (pos_ < src_.size() && (is_blank(src_[pos_]) || src_[pos_] == '\n')) {
      if (src_[pos_] == '\n') {
        ++line_;
        line_has_token_ = false;
      }
      ++pos_;
    }
  }

  // Advances to `stop` (exclusive), counting lines.
  void advance_to(std::size_t stop) {
    for (; pos_ < stop; ++pos_) {
      if (src_[pos_] == '\n') ++line_;
    }
  }

  Token next(bool after_include) {
    Token t{Tok::Punct, {}, pos_, pos_, line_, line_, !line_has_token_};
    line_has_token_ = true;
    const char c = src_[pos_];
    const char d = pos_ + 1 < src_.size() ? src_[pos_ + 1] : '\0';
    std::size_t content_begin = pos_, content_end = 0;
    if (c == '/' && d == '/') {
      t.kind = Tok::LineComment;
      content_begin = pos_ + 2;
      content_end = std::min(src_.find('\n', pos_), src_.size());
      advance_to(content_end);
    } else if (c == '/' && d == '*') {
      t.kind = Tok::BlockComment;
      content_begin = pos_ + 2;
      const std::size_t close = src_.find("*/", content_begin);
      content_end = close == std::string_view::npos ? src_.size() : close;
      advance_to(close == std::string_view::npos ? src_.size() : close + 2);
    } else if (c == '<' && after_include) {
      t.kind = Tok::Path;
      const std::size_t close = src_.find_first_of(">\n", pos_);
      advance_to(close == std::string_view::npos ? src_.size()
                                                 : close + (src_[close] == '>' ? 1 : 0));
      content_end = pos_;
    } else if (c == '"') {
      t.kind = Tok::String;
      std::size_t i = pos_ + 1;
      while (i < src_.size() && src_[i] != '"') i += src_[i] == '\\' ? 2 : 1;
      advance_to(std::min(i + 1, src_.size()));
      content_end = pos_;
    } else if (is_digit(c) || (c == '.' && is_digit(d))) {
      t.kind = Tok::Number;
      lex_number();
      content_end = pos_;
    } else if (is_ident_start(c)) {
      t.kind = Tok::Ident;
      while (pos_ < src_.size() && is_ident_char(src_[pos_])) ++pos_;
      content_end = pos_;
    } else {
      const bool two = (d == '=' && (c == '=' || c == '!' || c == '<' || c == '>')) ||
                       (c == '&' && d == '&') || (c == '|' && d == '|');
      pos_ += two ? 2 : 1;
      content_end = pos_;
    }
    t.text = src_.substr(content_begin, content_end - content_begin);
    t.end = pos_;
    t.end_line = line_;
    return t;
  }

  void lex_number() {
    while (pos_ < src_.size() && (is_digit(src_[pos_]) || src_[pos_] == '.')) ++pos_;
    if (pos_ < src_.size() && (src_[pos_] == 'e' || src_[pos_] == 'E')) {
      std::size_t i = pos_ + 1;
      if (i < src_.size() && (src_[i] == '+' || src_[i] == '-')) ++i;
      if (i < src_.size() && is_digit(src_[i])) {
        pos_ = i;
        while (pos_ < src_.size() && is_digit(src_[pos_])) ++pos_;
      }
    }
  }

  std::string_view src_;
  std::size_t pos_ = 0;
  int line_ = 1;
  bool line_has_token_ = false;
};

bool is_comment(const Token& t) {
  return t.kind == Tok::LineComment || t.kind == Tok::BlockComment;
}
bool is_punct(const Token& t, std::string_view p) { return t.kind == Tok::Punct && t.text == p; }

std::optional<double> to_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  bool in_string = false;
  std::size_t start = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '"') in_string = !in_string;
    if (s[i] == sep && !in_string) {
      parts.push_back(trim(s.substr(start, i - start)));
      start = i + 1;
    }
  }
  parts.push_back(trim(s.substr(start)));
  return parts;
}

// Reads a Customizer widget comment ("[...]") into p.range or p.options.
void apply_widget(std::string_view comment, ModelParameter& p) {
  comment = trim(comment);
  if (comment.size() < 2 || comment.front() != '[' || comment.back() != ']') return;
  const std::string_view inner = trim(comment.substr(1, comment.size() - 2));
  if (inner.empty()) return;
  const std::vector<std::string_view> items = split(inner, ',');
  if (items.size() == 1) {
    const std::vector<std::string_view> parts = split(inner, ':');
    std::vector<double> nums;
    for (std::string_view part : parts) {
      if (auto v = to_number(part)) nums.push_back(*v);
    }
    if (nums.size() == parts.size() && (parts.size() == 2 || parts.size() == 3)) {
      p.range = parts.size() == 2 ? Range{nums[0], 0, nums[1]} : Range{nums[0], nums[1], nums[2]};
      return;
    }
    if (parts.size() == 1 && nums.size() == 1) {  // "[50]": a slider with a maximum only
      p.range = Range{0, 0, nums[0]};
      return;
    }
  }
  for (std::string_view item : items) {
    const std::vector<std::string_view> value_label = split(item, ':');
    if (!value_label.front().empty()) p.options.emplace_back(value_label.front());
  }
}

// Index of the bracket closing the one at tokens[open], or npos.
std::size_t matching_bracket(const std::vector<const Token*>& tokens, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < tokens.size(); ++i) {
    if (is_punct(*tokens[i], "[")) ++depth;
    if (is_punct(*tokens[i], "]") && --depth == 0) return i;
  }
  return std::string_view::npos;
}

std::string kind_of(const std::vector<const Token*>& value) {
  if (value.empty()) return "expression";
  const Token& first = *value.front();
  if (value.size() == 1 && first.kind == Tok::Ident &&
      (first.text == "true" || first.text == "false")) {
    return "bool";
  }
  if (value.size() == 1 && first.kind == Tok::String) return "string";
  if (value.back()->kind == Tok::Number &&
      (value.size() == 1 ||
       (value.size() == 2 && (is_punct(first, "-") || is_punct(first, "+"))))) {
    return "number";
  }
  if (is_punct(first, "[") && matching_bracket(value, 0) == value.size() - 1) return "vector";
  return "expression";
}

// The value's source text: code tokens as written, with every gap that holds a comment or a
// line break folded to one space.
std::string value_text(std::string_view src, const std::vector<const Token*>& value,
                       const std::vector<bool>& gap_has_comment) {
  std::string out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (i > 0) {
      const std::string_view gap =
          src.substr(value[i - 1]->end, value[i]->begin - value[i - 1]->end);
      if (gap_has_comment[i] || gap.find('\n') != std::string_view::npos) {
        out += ' ';
      } else {
        out += gap;
      }
    }
    out += src.substr(value[i]->begin, value[i]->end - value[i]->begin);
  }
  return out;
}

class Parser {
 public:
  Parser(std::string_view src, std::vector<Token> tokens) : src_(src), toks_(std::move(tokens)) {
    for (std::size_t i = 0; i < toks_.size(); ++i) {
      if (toks_[i].kind == Tok::LineComment && toks_[i].first_on_line)
        standalone_comment_[toks_[i].line] = i;
    }
  }

  std::vector<ModelParameter> run() {
    std::size_t i = 0;
    while (i < toks_.size()) i = statement(i);
    return std::move(params_);
  }

 private:
  std::size_t next_code(std::size_t i) const {
    while (i < toks_.size() && is_comment(toks_[i])) ++i;
    return i;
  }

  void note_group(const Token& t) {
    const std::string_view s = trim(t.text);
    if (t.kind == Tok::BlockComment && s.size() >= 2 && s.front() == '[' && s.back() == ']') {
      group_ = std::string(trim(s.substr(1, s.size() - 2)));
    }
  }

  // Parses one top-level statement starting at or after i; returns the index after it.
  std::size_t statement(std::size_t i) {
    while (i < toks_.size() && is_comment(toks_[i])) note_group(toks_[i++]);
    if (i >= toks_.size()) return i;
    const std::size_t j = next_code(i + 1);
    if (toks_[i].kind == Tok::Ident && j < toks_.size() && is_punct(toks_[j], "=")) {
      return assignment(i, j);
    }
    if (toks_[i].kind == Tok::Ident && (toks_[i].text == "include" || toks_[i].text == "use")) {
      return j < toks_.size() && toks_[j].kind == Tok::Path ? j + 1 : i + 1;
    }
    // Anything else (module or function definition, module instantiation, if/for, block)
    // runs to a ';' or a '}' at depth 0.
    int depth = 0;
    for (; i < toks_.size(); ++i) {
      const Token& t = toks_[i];
      if (t.kind != Tok::Punct) continue;
      if (t.text == "(" || t.text == "[" || t.text == "{") ++depth;
      if (t.text == ")" || t.text == "]" || t.text == "}") depth = std::max(0, depth - 1);
      if (depth == 0 && (t.text == ";" || t.text == "}")) return i + 1;
    }
    return i;
  }

  std::size_t assignment(std::size_t name, std::size_t eq) {
    std::vector<const Token*> value;
    std::vector<bool> gap_has_comment;
    bool comment_pending = false;
    int depth = 0;
    std::size_t i = eq + 1;
    for (; i < toks_.size(); ++i) {
      const Token& t = toks_[i];
      if (is_comment(t)) {
        comment_pending = true;
        continue;
      }
      if (t.kind == Tok::Punct) {
        if (t.text == "(" || t.text == "[" || t.text == "{") ++depth;
        if (t.text == ")" || t.text == "]" || t.text == "}") depth = std::max(0, depth - 1);
        if (depth == 0 && t.text == ";") break;
      }
      gap_has_comment.push_back(comment_pending);
      comment_pending = false;
      value.push_back(&t);
    }
    ModelParameter p;
    p.name = std::string(toks_[name].text);
    p.line = toks_[name].line;
    p.default_value = value_text(src_, value, gap_has_comment);
    p.kind = kind_of(value);
    p.group = group_;
    if (auto it = standalone_comment_.find(p.line - 1); it != standalone_comment_.end()) {
      p.description = std::string(trim(toks_[it->second].text));
    }
    if (i < toks_.size() && i + 1 < toks_.size() && toks_[i + 1].kind == Tok::LineComment &&
        toks_[i + 1].line == toks_[i].end_line) {
      apply_widget(toks_[i + 1].text, p);
    }
    add(std::move(p));
    return std::min(i + 1, toks_.size());
  }

  void add(ModelParameter p) {
    for (ModelParameter& q : params_) {
      if (q.name == p.name) {
        q = std::move(p);
        return;
      }
    }
    params_.push_back(std::move(p));
  }

  std::string_view src_;
  std::vector<Token> toks_;
  std::map<int, std::size_t> standalone_comment_;  // line -> token: a line comment alone on it
  std::string group_;
  std::vector<ModelParameter> params_;
};

}  // namespace

std::vector<ModelParameter> parse_parameters(std::string_view scad_source) {
  return Parser(scad_source, Lexer(scad_source).run()).run();
}

std::string value_kind(std::string_view expression) {
  const std::string text = "v = " + std::string(expression) + ";\n";
  const auto ps = parse_parameters(text);
  return ps.size() == 1 && ps[0].name == "v" && trim(ps[0].default_value) == trim(expression) ? ps[0].kind
                                                                                                : "expression";
}

namespace {

std::string range_text(const Range& r) {
  auto num = [](double x) {
    std::string t = std::to_string(x);
    while (!t.empty() && t.back() == '0') t.pop_back();
    if (!t.empty() && t.back() == '.') t.pop_back();
    return t;
  };
  return "[" + num(r.min) + (r.step > 0 ? ":" + num(r.step) : "") + ":" + num(r.max) + "]";
}

bool is_option(const ModelParameter& p, std::string_view value) {
  const auto v = to_number(value);
  for (const std::string& o : p.options) {
    if (trim(o) == trim(value)) return true;
    if (const auto n = to_number(o); v && n && *n == *v) return true;
  }
  return false;
}

}  // namespace

ValueCheck check_value(const ModelParameter& p, std::string_view value) {
  ValueCheck c;
  const std::string kind = value_kind(value);
  const std::string given = p.name + "=" + std::string(trim(value));
  if (p.kind != "expression" && kind != p.kind) {
    const std::map<std::string, std::string> kExpected = {
        {"number", "a number (e.g. -D " + p.name + "=" + p.default_value + ")"},
        {"bool", "true or false"},
        {"string", "a quoted string (e.g. -D '" + p.name + "=\"text\"')"},
        {"vector", "a vector [...]"}};
    const auto it = kExpected.find(p.kind);
    c.error = "-D " + given + ": parameter '" + p.name + "' is a " + p.kind + " (its default is " + p.default_value +
              "); expected " + (it == kExpected.end() ? p.kind : it->second);
    return c;
  }
  std::string compact(trim(value));
  compact.erase(std::remove(compact.begin(), compact.end(), ' '), compact.end());
  if (p.range && kind == "number" && to_number(compact)) {
    const double v = *to_number(compact);
    if (v < p.range->min || v > p.range->max)
      c.warning = "-D " + given + " is outside the Customizer range " + range_text(*p.range) + " of '" + p.name + "'";
  } else if (!p.options.empty() && !is_option(p, value)) {
    std::string list;
    for (const std::string& o : p.options) list += (list.empty() ? "" : ", ") + o;
    c.warning = "-D " + given + " is not among the Customizer options [" + list + "] of '" + p.name + "'";
  }
  return c;
}

std::vector<ModelParameter> read_parameters(const std::filesystem::path& scad) {
  return parse_parameters(read_input_file(scad));
}

}  // namespace vtm::io
