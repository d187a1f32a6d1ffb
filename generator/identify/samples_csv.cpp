#include "identify/samples_csv.hpp"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unordered_map>

namespace kedyn {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// 1-based column in characters of byte `offset` of `line` (UTF-8: continuation
// bytes do not start a character).
int column_of(std::string_view line, size_t offset) {
  int col = 1;
  for (size_t i = 0; i < offset && i < line.size(); ++i)
    if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++col;
  return col;
}

// One cell: its trimmed text and the byte offset of that text in its line.
struct Cell {
  std::string_view text;
  size_t offset;
};

// Splits `line` (comment already removed) at commas into `cells` (reused).
void split(std::string_view line, std::vector<Cell>& cells) {
  cells.clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::string_view raw = line.substr(start, end - start);
    const std::string_view t = trim(raw);
    const size_t lead = t.empty() ? 0 : static_cast<size_t>(t.data() - raw.data());
    cells.push_back({t, start + lead});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

}  // namespace

Samples parse_samples_csv(std::string_view text, const std::string& file) {
  Samples out;
  out.file = file;
  std::vector<Cell> cells;
  size_t n_cols = 0;
  int line_no = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view full = line;  // for columns in messages
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    if (trim(line).empty()) continue;
    split(line, cells);
    if (out.header_line == 0) {
      out.header_line = line_no;
      std::unordered_map<std::string_view, size_t> seen;
      for (size_t c = 0; c < cells.size(); ++c) {
        const SourcePos at{line_no, column_of(full, cells[c].offset)};
        if (cells[c].text.empty()) throw DataFileError(file, at, "empty column name in the header");
        const auto [it, fresh] = seen.emplace(cells[c].text, c);
        if (!fresh)
          throw DataFileError(file, at,
                              "duplicated column '" + std::string(cells[c].text) + "' (also column " +
                                  std::to_string(it->second + 1) + " of the header)");
        out.columns.emplace_back(cells[c].text);
      }
      n_cols = out.columns.size();
      continue;
    }
    if (cells.size() != n_cols)
      throw DataFileError(file, {line_no, 1},
                          "expected " + std::to_string(n_cols) + " cells (one per column of the header), got " +
                              std::to_string(cells.size()));
    for (const Cell& cell : cells) {
      if (cell.text.empty())
        throw DataFileError(file, {line_no, column_of(full, cell.offset)}, "empty cell (expected a number)");
      std::string_view t = cell.text;
      // from_chars takes no leading '+', which a CSV writer may emit
      if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
      double v = 0;
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (ec == std::errc::result_out_of_range || (ec == std::errc() && end == t.data() + t.size() && !std::isfinite(v)))
        throw DataFileError(file, {line_no, column_of(full, cell.offset)},
                            "'" + std::string(cell.text) + "' is not a finite number");
      if (ec != std::errc() || end != t.data() + t.size())
        throw DataFileError(file, {line_no, column_of(full, cell.offset)},
                            "'" + std::string(cell.text) + "' is not a number");
      out.values.push_back(v);
    }
    out.lines.push_back(line_no);
  }
  if (out.header_line == 0) throw DataFileError(file, {}, "no header row (the file has no line but blanks and comments)");
  if (out.rows() == 0) throw DataFileError(file, {out.header_line, 1}, "a header but no sample row");
  return out;
}

Samples read_samples_csv(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw DataFileError(path, {}, "cannot read the file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataFileError(path, {}, std::string("cannot open the file: ") + std::strerror(errno));
  // one read of the whole file: the parser then works on views of it
  std::string text;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > 0) {
    text.resize(size_t(size));
    in.seekg(0);
    in.read(text.data(), size);
  }
  if (size < 0 || in.bad() || (size > 0 && in.gcount() != size)) throw DataFileError(path, {}, "cannot read the file");
  return parse_samples_csv(text, path);
}

std::vector<size_t> find_columns(const Samples& s, const std::vector<std::string>& required,
                                 std::vector<std::string>* warnings) {
  std::unordered_map<std::string_view, size_t> index;
  for (size_t c = 0; c < s.columns.size(); ++c) index.emplace(s.columns[c], c);
  std::vector<size_t> out;
  out.reserve(required.size());
  std::vector<std::string> missing;
  std::vector<bool> used(s.columns.size(), false);
  for (const auto& name : required) {
    const auto it = index.find(name);
    if (it == index.end()) {
      missing.push_back(name);
      continue;
    }
    out.push_back(it->second);
    used[it->second] = true;
  }
  if (!missing.empty()) {
    std::string message = "missing column '" + missing[0] + "'";
    if (missing.size() > 1)
      message += " (and " + std::to_string(missing.size() - 1) + " other" + (missing.size() > 2 ? "s" : "") +
                 " of the " + std::to_string(required.size()) + " required columns)";
    throw DataFileError(s.file, {s.header_line, 1}, message);
  }
  if (warnings)
    for (size_t c = 0; c < s.columns.size(); ++c)
      if (!used[c]) warnings->push_back("unknown column '" + s.columns[c] + "' ignored");
  return out;
}

}  // namespace kedyn
