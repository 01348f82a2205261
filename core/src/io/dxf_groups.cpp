// The lexical layer of the DXF reader: an ASCII DXF file is a sequence of group-code pairs (a line with
// an integer code, a line with its value), grouped into SECTION … ENDSEC blocks and ended by EOF
// (Autodesk's DXF reference, "DXF Format"). This pass runs before libdime sees anything: it finds
// every structural error with its line number, and keeps each value's text so reals are read at full
// double precision. Linear time; no recursion.
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "dxf_internal.hpp"

namespace matmesh::io::dxf {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& what, int line) {
  throw Error(name + ": " + what + " at line " + std::to_string(line));
}

// A short printable excerpt of bad input for a message (the message must stay one line).
std::string excerpt(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 24)) out += (static_cast<unsigned char>(c) < 32 || c == 127) ? '?' : c;
  if (s.size() > 24) out += "...";
  return "'" + out + "'";
}

bool isBlank(char c) { return c == ' ' || c == '\t'; }

}  // namespace

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

namespace {

// Splits groups[begin, end) of an ENTITIES section into records; VERTEX records after a POLYLINE are
// its vertices up to SEQEND (a missing SEQEND ends them at the next other entity).
void addRecords(File& file, size_t begin, size_t end, const std::string& name) {
  const auto& gs = file.groups;
  if (begin < end && gs[begin].code != 0)
    fail(name, "group code " + std::to_string(gs[begin].code) + " outside an entity", gs[begin].line);
  long polyline = -1;  // the POLYLINE collecting VERTEX records, if any
  for (size_t r = begin; r < end;) {
    Record rec;
    rec.name = trimmed(gs[r].value);
    rec.line = gs[r].line + 1;
    rec.begin = r;
    for (++r; r < end && gs[r].code != 0;) ++r;
    rec.end = r;
    if (rec.name == "VERTEX" && polyline >= 0) {
      file.records[polyline].vertices.push_back(file.records.size());
    } else if (rec.name == "SEQEND") {
      polyline = -1;
    } else {
      polyline = rec.name == "POLYLINE" ? static_cast<long>(file.records.size()) : -1;
    }
    file.records.push_back(rec);
  }
}

}  // namespace

double toReal(const Group& g, const std::string& name) {
  std::string_view s = trimmed(g.value);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || end != s.data() + s.size() || (ec != std::errc() && ec != std::errc::result_out_of_range))
    fail(name, "bad number " + excerpt(g.value) + " for group code " + std::to_string(g.code), g.line + 1);
  // from_chars leaves v alone when out of range; strtod tells overflow (±HUGE_VAL) from underflow.
  if (ec == std::errc::result_out_of_range) v = std::strtod(std::string(s).c_str(), nullptr);
  if (!std::isfinite(v))
    fail(name, "value " + excerpt(g.value) + " (NaN or infinite) for group code " + std::to_string(g.code),
         g.line + 1);
  return v;
}

long toInteger(const Group& g, const std::string& name) {
  std::string_view s = trimmed(g.value);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    fail(name, "bad integer " + excerpt(g.value) + " for group code " + std::to_string(g.code), g.line + 1);
  return v;
}

File parseFile(std::string_view text, const std::string& name) {
  if (text.substr(0, 18) == "AutoCAD Binary DXF")
    throw Error(name + ": binary DXF is not supported (save the drawing as ASCII DXF), at line 1");
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);

  // Lines, split at LF, CRLF or a lone CR.
  std::vector<std::string_view> lines;
  for (size_t i = 0; i < text.size();) {
    size_t j = i;
    while (j < text.size() && text[j] != '\n' && text[j] != '\r') {
      if (text[j] == '\0') fail(name, "NUL byte: not an ASCII DXF file", static_cast<int>(lines.size()) + 1);
      ++j;
    }
    lines.push_back(text.substr(i, j - i));
    if (j < text.size() && text[j] == '\r' && j + 1 < text.size() && text[j + 1] == '\n') ++j;
    i = j + 1;
  }
  while (!lines.empty() && trimmed(lines.back()).empty()) lines.pop_back();
  if (lines.empty()) throw Error(name + ": empty file");

  File file;
  for (size_t i = 0; i < lines.size(); i += 2) {
    const int line = static_cast<int>(i) + 1;
    Group g;
    g.line = line;
    const long code = [&] {
      std::string_view s = trimmed(lines[i]);
      long c = 0;
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), c);
      if (s.empty() || ec != std::errc() || end != s.data() + s.size())
        fail(name, "expected a group code, found " + excerpt(lines[i]), line);
      return c;
    }();
    // Codes of the DXF reference: -5 … 1071.
    if (code < -5 || code > 1071) fail(name, "invalid group code " + std::to_string(code), line);
    if (i + 1 >= lines.size())
      fail(name, "truncated file: group code " + std::to_string(code) + " has no value", line);
    g.code = static_cast<int>(code);
    g.value = lines[i + 1];
    if (g.code == 999) continue;  // comment
    file.groups.push_back(g);
  }

  // Sections. Everything outside ENTITIES is skipped; only its framing is checked.
  const auto& gs = file.groups;
  auto is = [&](size_t k, int code, std::string_view v) {
    return gs[k].code == code && trimmed(gs[k].value) == v;
  };
  bool eof = false;
  bool entities = false;
  size_t k = 0;
  while (k < gs.size()) {
    if (is(k, 0, "EOF")) {
      eof = true;
      break;
    }
    if (!is(k, 0, "SECTION"))
      fail(name,
           "expected SECTION or EOF, found group " + std::to_string(gs[k].code) + " " + excerpt(gs[k].value),
           gs[k].line);
    const int section_line = gs[k].line;
    if (k + 1 >= gs.size() || gs[k + 1].code != 2) fail(name, "SECTION without a name", section_line);
    const std::string_view section = trimmed(gs[k + 1].value);
    size_t end = k + 2;
    while (end < gs.size() && !is(end, 0, "ENDSEC")) {
      if (is(end, 0, "SECTION") || is(end, 0, "EOF"))
        fail(name, "section " + std::string(section) + " has no ENDSEC (truncated file?)", section_line);
      ++end;
    }
    if (end >= gs.size())
      fail(name, "truncated file: section " + std::string(section) + " has no ENDSEC", section_line);
    if (section == "ENTITIES") {
      entities = true;
      addRecords(file, k + 2, end, name);
    }
    k = end + 1;
  }
  if (!eof) {
    const int last = gs.empty() ? static_cast<int>(lines.size()) : gs.back().line + 1;
    fail(name, "truncated file: no EOF", last);
  }
  if (!entities) throw Error(name + ": no ENTITIES section in the file");
  return file;
}

}  // namespace matmesh::io::dxf
