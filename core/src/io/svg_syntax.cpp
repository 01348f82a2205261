// The micro-syntaxes inside SVG attribute values (svg_internal.hpp): numbers (SVG 1.1, 4.2 and the path
// grammar of 8.3.9, so `.5.5` is two numbers and `-.5-.5` too), path data with every command (8.3),
// transform lists (7.6), number lists and lengths. Hand-written scanners, one pass each, so the time
// is linear in the attribute's length and every error names its column.
#include "svg_internal.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace matmesh::io::svg {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// A character for a one-line message: printable ASCII as is, anything else as \xNN.
std::string shown(char c) {
  if (c >= 0x20 && c < 0x7f) return std::string(1, c);
  static const char* hex = "0123456789abcdef";
  const auto u = static_cast<unsigned char>(c);
  return std::string("\\x") + hex[u >> 4] + hex[u & 15];
}

class Scanner {
 public:
  Scanner(std::string_view s, const char* what) : s_(s), what_(what) {}

  bool atEnd() const { return pos_ >= s_.size(); }
  char peek() const { return atEnd() ? '\0' : s_[pos_]; }
  void advance() { ++pos_; }
  size_t column() const { return pos_ + 1; }
  void skipSpace() {
    while (!atEnd() && isSpace(s_[pos_])) ++pos_;
  }
  // Commas and whitespace between values; more lenient than the grammar, which allows one comma.
  void skipSeparators() {
    while (!atEnd() && (isSpace(s_[pos_]) || s_[pos_] == ',')) ++pos_;
  }
  bool startsNumber() const {
    const char c = peek();
    return isDigit(c) || c == '.' || c == '-' || c == '+';
  }

  [[noreturn]] void fail(std::string what) const { throw SyntaxError{std::move(what), column()}; }
  [[noreturn]] void unexpected() const {
    if (atEnd()) fail(std::string(what_) + " ends early");
    fail(std::string("bad ") + what_ + " '" + shown(peek()) + "'");
  }
  void expect(char c) {
    if (peek() != c) unexpected();
    ++pos_;
  }

  // sign? (digits ('.' digits?)? | '.' digits) (('e'|'E') sign? digits)?
  double number() {
    const size_t begin = pos_;
    const bool negative = peek() == '-';
    if (peek() == '-' || peek() == '+') ++pos_;
    const size_t int_begin = pos_;
    while (isDigit(peek())) ++pos_;
    const size_t int_end = pos_;
    size_t frac_begin = pos_, frac_end = pos_;
    if (peek() == '.') {
      frac_begin = ++pos_;
      while (isDigit(peek())) ++pos_;
      frac_end = pos_;
    }
    if (int_end == int_begin && frac_end == frac_begin)
      throw SyntaxError{"bad number '" + excerpt(s_.substr(begin, pos_ - begin)) + "'", begin + 1};
    // An exponent only when digits follow, so "1em" is a number and a unit.
    long long exponent = 0;
    if (peek() == 'e' || peek() == 'E') {
      size_t e = pos_ + 1;
      const bool exp_negative = e < s_.size() && s_[e] == '-';
      if (e < s_.size() && (s_[e] == '-' || s_[e] == '+')) ++e;
      if (e < s_.size() && isDigit(s_[e])) {
        pos_ = e;
        while (isDigit(peek())) {  // saturated: only its sign and rough size matter below
          exponent = std::min(exponent * 10 + (peek() - '0'), 1'000'000'000LL);
          ++pos_;
        }
        if (exp_negative) exponent = -exponent;
      }
    }
    const char* first = s_.data() + (s_[begin] == '+' ? begin + 1 : begin);
    double value = 0;
    const auto [end, ec] = std::from_chars(first, s_.data() + pos_, value);
    if (ec == std::errc::result_out_of_range) {
      // Underflow reads as zero, overflow is an error: the decimal exponent of the leading significant
      // digit tells them apart.
      long long lead = 0;
      size_t i = int_begin;
      while (i < int_end && s_[i] == '0') ++i;
      if (i < int_end) {
        lead = static_cast<long long>(int_end - i) - 1;
      } else {
        i = frac_begin;
        while (i < frac_end && s_[i] == '0') ++i;
        lead = -static_cast<long long>(i - frac_begin) - 1;
      }
      if (lead + exponent < 0) return negative ? -0.0 : 0.0;
      throw SyntaxError{"number out of range '" + excerpt(s_.substr(begin, pos_ - begin)) + "'", begin + 1};
    }
    if (ec != std::errc() || end != s_.data() + pos_ || !std::isfinite(value))
      throw SyntaxError{"bad number '" + excerpt(s_.substr(begin, pos_ - begin)) + "'", begin + 1};
    return value;
  }

  double nextNumber() {
    skipSeparators();
    if (!startsNumber()) unexpected();
    return number();
  }

  bool nextFlag() {
    skipSeparators();
    const char c = peek();
    if (c != '0' && c != '1') {
      if (atEnd()) unexpected();
      fail("bad arc flag '" + shown(c) + "'");
    }
    ++pos_;
    return c == '1';
  }

  std::string_view identifier() {
    const size_t begin = pos_;
    while (isLetter(peek())) ++pos_;
    return s_.substr(begin, pos_ - begin);
  }

 private:
  std::string_view s_;
  const char* what_;
  size_t pos_ = 0;
};

bool isCommand(char c) {
  switch (c) {
    case 'M': case 'm': case 'L': case 'l': case 'H': case 'h': case 'V': case 'v': case 'C': case 'c':
    case 'S': case 's': case 'Q': case 'q': case 'T': case 't': case 'A': case 'a': case 'Z': case 'z':
      return true;
    default:
      return false;
  }
}

double radians(double deg) { return std::fmod(deg, 360.0) * kPi / 180.0; }

}  // namespace

std::string excerpt(std::string_view s) {
  return s.size() <= 40 ? std::string(s) : std::string(s.substr(0, 37)) + "...";
}

void parsePathData(std::string_view d, OutlineBuilder& b) {
  Scanner s(d, "path data");
  char cmd = 0;
  // The previous command's last control point, for the reflections of S and T (8.3.6, 8.3.7).
  enum class Prev { Other, Cubic, Quadratic } prev = Prev::Other;
  Vec2 control{0.0};
  for (;;) {
    s.skipSeparators();
    if (s.atEnd()) break;
    const size_t column = s.column();
    const char c = s.peek();
    if (isCommand(c)) {
      if (cmd == 0 && c != 'M' && c != 'm')
        s.fail("path data must begin with a moveto, found '" + shown(c) + "'");
      cmd = c;
      s.advance();
    } else if (cmd == 0 || cmd == 'Z' || cmd == 'z' || !s.startsNumber()) {
      s.unexpected();
    } else if (cmd == 'M' || cmd == 'm') {
      cmd = cmd == 'M' ? 'L' : 'l';  // coordinates after a moveto's first pair are implicit linetos
    }
    b.at(column);
    const bool rel = cmd >= 'a';
    const Vec2 p0 = b.current();
    auto point = [&] {
      const double x = s.nextNumber();
      const double y = s.nextNumber();
      return rel ? p0 + Vec2{x, y} : Vec2{x, y};
    };
    Prev now = Prev::Other;
    switch (cmd) {
      case 'M': case 'm': b.moveTo(point()); break;
      case 'L': case 'l': b.lineTo(point()); break;
      case 'H': case 'h': {
        const double x = s.nextNumber();
        b.lineTo({rel ? p0.x + x : x, p0.y});
        break;
      }
      case 'V': case 'v': {
        const double y = s.nextNumber();
        b.lineTo({p0.x, rel ? p0.y + y : y});
        break;
      }
      case 'C': case 'c': case 'S': case 's': {
        const bool smooth = cmd == 'S' || cmd == 's';
        const Vec2 c1 = !smooth ? point() : prev == Prev::Cubic ? 2.0 * p0 - control : p0;
        const Vec2 c2 = point();
        const Vec2 p = point();
        b.cubicTo(c1, c2, p);
        control = c2, now = Prev::Cubic;
        break;
      }
      case 'Q': case 'q': case 'T': case 't': {
        const bool smooth = cmd == 'T' || cmd == 't';
        const Vec2 c1 = !smooth ? point() : prev == Prev::Quadratic ? 2.0 * p0 - control : p0;
        const Vec2 p = point();
        b.quadTo(c1, p);
        control = c1, now = Prev::Quadratic;
        break;
      }
      case 'A': case 'a': {
        const double rx = s.nextNumber(), ry = s.nextNumber(), rotation = s.nextNumber();
        const bool large_arc = s.nextFlag(), sweep = s.nextFlag();
        b.arcTo(rx, ry, rotation, large_arc, sweep, point());
        break;
      }
      default: b.close(); break;  // Z, z
    }
    prev = now;
  }
}

Affine parseTransform(std::string_view text) {
  Scanner s(text, "transform");
  Affine m;
  for (;;) {
    s.skipSeparators();
    if (s.atEnd()) break;
    const size_t column = s.column();
    const std::string_view name = s.identifier();
    if (name.empty()) s.unexpected();
    s.skipSpace();
    s.expect('(');
    double v[6] = {};
    int n = 0;
    for (;;) {
      s.skipSeparators();
      if (s.peek() == ')' || !s.startsNumber()) break;
      if (n == 6) s.fail("too many arguments to " + excerpt(name));
      v[n++] = s.number();
    }
    s.expect(')');
    Affine t;
    if (name == "matrix" && n == 6) {
      t = {v[0], v[1], v[2], v[3], v[4], v[5]};
    } else if (name == "translate" && (n == 1 || n == 2)) {
      t.e = v[0], t.f = n == 2 ? v[1] : 0.0;
    } else if (name == "scale" && (n == 1 || n == 2)) {
      t.a = v[0], t.d = n == 2 ? v[1] : v[0];
    } else if (name == "rotate" && (n == 1 || n == 3)) {
      const double a = radians(v[0]), cs = std::cos(a), sn = std::sin(a);
      const Vec2 c = n == 3 ? Vec2{v[1], v[2]} : Vec2{0.0};
      // translate(c) rotate(a) translate(-c)
      t = {cs, sn, -sn, cs, c.x - cs * c.x + sn * c.y, c.y - sn * c.x - cs * c.y};
    } else if (name == "skewX" && n == 1) {
      t.c = std::tan(radians(v[0]));
    } else if (name == "skewY" && n == 1) {
      t.b = std::tan(radians(v[0]));
    } else {
      throw SyntaxError{"bad transform '" + excerpt(name) + "' with " + std::to_string(n) + " arguments",
                        column};
    }
    m = m * t;
  }
  return m;
}

std::vector<double> parseNumberList(std::string_view text) {
  Scanner s(text, "number list");
  std::vector<double> v;
  for (;;) {
    s.skipSeparators();
    if (s.atEnd()) break;
    if (!s.startsNumber()) s.unexpected();
    v.push_back(s.number());
  }
  return v;
}

double parseLength(std::string_view text) {
  Scanner s(text, "length");
  s.skipSpace();
  if (!s.startsNumber()) s.unexpected();
  const double v = s.number();
  const size_t unit_column = s.column();
  std::string_view unit = "%";
  if (s.peek() == '%') s.advance();
  else unit = s.identifier();
  s.skipSpace();
  if (!s.atEnd()) s.unexpected();
  // CSS absolute units at 96 user units per inch (SVG 1.1, 7.10).
  double scale = 0;
  if (unit.empty() || unit == "px") scale = 1;
  else if (unit == "in") scale = 96;
  else if (unit == "cm") scale = 96 / 2.54;
  else if (unit == "mm") scale = 96 / 25.4;
  else if (unit == "pt") scale = 96.0 / 72;
  else if (unit == "pc") scale = 16;
  else if (unit == "%" || unit == "em" || unit == "ex")
    throw SyntaxError{"unsupported relative unit '" + excerpt(unit) + "'", unit_column};
  else
    throw SyntaxError{"bad length unit '" + excerpt(unit) + "'", unit_column};
  return v * scale;
}

}  // namespace matmesh::io::svg
