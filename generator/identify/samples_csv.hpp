// The measured samples of `kedyn identify` (SPEC §11): a CSV file with a
// header row of column names and one sample per row.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "identify/errors.hpp"

namespace kedyn {

struct Samples {
  std::string file;                  // as given, for messages
  std::vector<std::string> columns;  // header names, file order
  int header_line = 0;
  std::vector<double> values;  // rows() x columns.size(), row-major
  std::vector<int> lines;      // the file line of each row

  size_t rows() const { return lines.size(); }
  const double* row(size_t r) const { return values.data() + r * columns.size(); }
};

// Comma separated; `#` starts a comment (whole-line or trailing); blank lines
// are skipped; cells are trimmed of spaces and tabs; CRLF is accepted. Every
// cell after the header must be a finite number. Throws DataFileError.
Samples parse_samples_csv(std::string_view text, const std::string& file);
Samples read_samples_csv(const std::string& path);

// The index in s.columns of each of `required`, in that order. A missing
// column throws DataFileError (at the header) naming the first missing one
// and counting the rest; each column that is not required adds a warning.
std::vector<size_t> find_columns(const Samples& s, const std::vector<std::string>& required,
                                 std::vector<std::string>* warnings);

}  // namespace kedyn
