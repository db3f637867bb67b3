// A strict reader for small numeric CSV files: drag curves (mach, cd), thrust curves (time_s,
// thrust_N), wind profiles, tabulated atmospheres. Every error names the file, the 1-based line and
// the 1-based column of the offending field's first character, and says what was expected.
//
// Format accepted (documented for users in the same words):
//  - One record per line, fields separated by commas; spaces and tabs around a field are ignored.
//    Line endings LF or CRLF; a UTF-8 byte-order mark at the start of the file is ignored.
//  - '#' starts a comment that runs to the end of the line (whole-line or after the data).
//    Blank lines and comment-only lines are skipped (they still count for line numbers).
//  - The first remaining line is the header: the column names, each non-empty and unique
//    (surrounding double quotes are removed: "mach" is the name mach). Units belong in the names
//    (altitude_m, thrust_N).
//  - Every later line has exactly as many fields as the header; each field is a finite decimal
//    number (1, -2.5, +3e-4, .5); NaN, infinities, hexadecimal and empty fields are errors.
//  - HeaderMode::optional: when the first remaining line parses entirely as numbers it is data and
//    the columns take the names of required_columns (RocketPy drag curves often have no header).
//
// Nothing here is on a hot path; the reader allocates freely.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ascent/io/input_error.hpp"
#include "ascent/math/number_text.hpp"  // format_number, for the messages

namespace ascent::io {

/// Whether the first non-comment line must be a header.
enum class HeaderMode {
  required,  ///< The first line names the columns; a first line of numbers is an error.
  optional,  ///< A first line that parses as numbers is data; columns are then required_columns.
};

/// A numeric table read from a file. rows[i][j] is the value of column j on data row i.
struct NumericTable {
  std::vector<std::string> columns;       ///< Column names, in file order.
  std::vector<std::vector<double>> rows;  ///< One vector per data row, columns.size() values.
  std::vector<int> line_of_row;           ///< 1-based file line of each data row.
  std::vector<std::vector<int>> column_of_field;  ///< 1-based character column of each field.
  int header_line = 0;  ///< 1-based line of the header; 0 if there was none.

  /// Index of the column called `name`, or npos if there is none.
  std::size_t index_of(std::string_view name) const noexcept;
  /// The values of column `index`, top to bottom. Throws std::out_of_range for a bad index.
  std::vector<double> column(std::size_t index) const;
  /// The values of the column called `name`. Throws std::out_of_range if there is none.
  std::vector<double> column(std::string_view name) const;

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

/// Reads `file`. Throws InputError (file, line, column, message) on:
///  - a missing or unreadable file ("cannot open file: ..."),
///  - a file with no header or no data rows ("empty file: ..." / "no data rows ..."),
///  - an empty or duplicate column name, or a first line of numbers under HeaderMode::required,
///  - a line with the wrong number of fields ("expected N fields ..., found M"),
///  - a field that is not a number ("expected a number, found 'abc'"), or NaN / infinite,
///  - a required column that the header lacks ("missing required column 'cd' (found: a, b)").
/// Under HeaderMode::optional a headerless file must have exactly required_columns.size() fields.
NumericTable read_numeric_csv(const std::filesystem::path& file,
                              const std::vector<std::string>& required_columns = {},
                              HeaderMode header_mode = HeaderMode::required);

/// Parses a whole field as a finite double: optional sign, digits, optional fraction and exponent.
/// Returns false (leaving `value` untouched) for anything else, including NaN, inf and "".
bool parse_finite_double(std::string_view text, double& value) noexcept;

/// Throws InputError at the first row whose value in `column_index` is not greater than the value
/// on the row before it (line and column of that field; the message names both values and lines).
void require_strictly_increasing(const NumericTable& table, std::size_t column_index,
                                 const std::filesystem::path& file);

}  // namespace ascent::io
