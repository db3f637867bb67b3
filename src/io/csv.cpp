#include "ascent/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "ascent/io/input_error.hpp"
#include "ascent/io/text_file.hpp"

namespace ascent::io {

namespace {

struct Field {
  std::string_view text;  // trimmed
  int column = 0;         // 1-based column of the first character (of the field's start if empty)
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_blank(s[b])) ++b;
  while (e > b && is_blank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

// Splits a comment-free line on commas. Columns are 1-based positions in the line.
std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t first = start;
    while (first < end && is_blank(line[first])) ++first;
    Field f;
    f.text = trim(line.substr(start, end - start));
    // NOTE: an empty field is reported at the position where it starts (just after the comma).
    f.column = static_cast<int>((first < end ? first : start) + 1);
    fields.push_back(f);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += ", ";
    s += names[i];
  }
  return s;
}

std::string in_quotes(std::string_view s) { return quoted_input(s); }

std::string strip_quotes(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  return std::string(s);
}

bool all_numeric(const std::vector<Field>& fields) {
  double v = 0.0;
  for (const Field& f : fields)
    if (!parse_finite_double(f.text, v)) return false;
  return true;
}

// Parses one data line into `values`, throwing InputError at the offending field.
void parse_data_line(const std::filesystem::path& file, int line_no, std::string_view content,
                     const std::vector<Field>& fields, std::size_t expected,
                     const std::string& expectation, std::vector<double>& values,
                     std::vector<int>& columns) {
  if (fields.size() != expected) {
    // NOTE: too many fields points at the first extra one; too few points just past the end of the
    // line, where the missing field would have to start.
    std::size_t right = content.size();
    while (right > 0 && is_blank(content[right - 1])) --right;
    const int column =
        fields.size() > expected ? fields[expected].column : static_cast<int>(right + 1);
    throw InputError(file, line_no, column,
                     "expected " + std::to_string(expected) + " fields " + expectation +
                         ", found " + std::to_string(fields.size()));
  }
  values.assign(expected, 0.0);
  columns.assign(expected, 0);
  for (std::size_t j = 0; j < expected; ++j) {
    const Field& f = fields[j];
    columns[j] = f.column;
    if (f.text.empty())
      throw InputError(file, line_no, f.column, "expected a number, found an empty field");
    double v = 0.0;
    if (!parse_finite_double(f.text, v)) {
      // Distinguish NaN / infinity (numbers, but not finite) from text that is no number at all.
      double any = 0.0;
      std::string_view t = f.text;
      if (!t.empty() && t.front() == '+') t.remove_prefix(1);
      const auto r = std::from_chars(t.data(), t.data() + t.size(), any);
      if (r.ptr == t.data() + t.size() && r.ec == std::errc::result_out_of_range)
        throw InputError(file, line_no, f.column,
                         "number out of the range of a double: " + in_quotes(f.text));
      if (r.ptr == t.data() + t.size() && r.ec == std::errc())
        throw InputError(file, line_no, f.column,
                         "expected a finite number, found " + in_quotes(f.text));
      throw InputError(file, line_no, f.column, "expected a number, found " + in_quotes(f.text));
    }
    values[j] = v;
  }
}

}  // namespace

bool parse_finite_double(std::string_view text, double& value) noexcept {
  if (text.empty()) return false;
  std::string_view t = text;
  // NOTE: std::from_chars rejects a leading '+', which people do write ("+1.5e3"); accept it here,
  // but only directly before a digit or a decimal point ("+-1" and "+" stay errors).
  if (t.front() == '+') {
    t.remove_prefix(1);
    if (t.empty() || !(t.front() == '.' || (t.front() >= '0' && t.front() <= '9'))) return false;
  }
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) return false;
  if (!std::isfinite(v)) return false;
  value = v;
  return true;
}

std::size_t NumericTable::index_of(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  return npos;
}

std::vector<double> NumericTable::column(std::size_t index) const {
  if (index >= columns.size())
    throw std::out_of_range("NumericTable::column: index " + std::to_string(index) +
                            " out of range (" + std::to_string(columns.size()) + " columns)");
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(row[index]);
  return out;
}

std::vector<double> NumericTable::column(std::string_view name) const {
  const std::size_t i = index_of(name);
  if (i == npos) throw std::out_of_range("NumericTable::column: no column " + in_quotes(name));
  return column(i);
}

NumericTable read_numeric_csv(const std::filesystem::path& file,
                              const std::vector<std::string>& required_columns,
                              HeaderMode header_mode) {
  std::ifstream in = open_input(file);

  const std::string required_list =
      required_columns.empty() ? std::string() : " (" + join(required_columns) + ")";

  NumericTable table;
  std::string raw;
  int line_no = 0;
  bool have_columns = false;
  std::string expectation;  // how the expected field count came about, for messages
  std::vector<double> values;
  std::vector<int> field_columns;

  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    std::string_view line(raw);
    if (line_no == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    const std::size_t hash = line.find('#');
    const std::string_view content = hash == std::string_view::npos ? line : line.substr(0, hash);
    if (trim(content).empty()) continue;
    const std::vector<Field> fields = split_fields(content);

    if (!have_columns) {
      have_columns = true;
      const bool numeric = all_numeric(fields);
      if (numeric && header_mode == HeaderMode::optional) {
        // Headerless file: this line is data, the columns are the required ones.
        if (required_columns.empty()) {
          for (std::size_t j = 0; j < fields.size(); ++j)
            table.columns.push_back("column_" + std::to_string(j + 1));
          expectation = "(as on line " + std::to_string(line_no) + ")";
        } else {
          table.columns = required_columns;
          expectation = "(" + join(required_columns) + ") in a file without a header";
        }
        // Falls through to parse this line as data.
      } else {
        if (numeric)
          throw InputError(
              file, line_no, fields.front().column,
              "expected a header line naming the columns" + required_list + ", found numbers");
        table.header_line = line_no;
        for (const Field& f : fields) {
          std::string name = strip_quotes(f.text);
          if (name.empty())
            throw InputError(file, line_no, f.column, "empty column name in the header");
          for (const std::string& seen : table.columns)
            if (seen == name)
              throw InputError(file, line_no, f.column, "duplicate column name " + in_quotes(name));
          table.columns.push_back(std::move(name));
        }
        for (const std::string& name : required_columns)
          if (table.index_of(name) == NumericTable::npos)
            throw InputError(file, line_no, 0,
                             "missing required column " + in_quotes(name) +
                                 " (found: " + join(table.columns) + ")");
        expectation = "(as in the header on line " + std::to_string(line_no) + ")";
        continue;
      }
    }

    parse_data_line(file, line_no, content, fields, table.columns.size(), expectation, values,
                    field_columns);
    table.rows.push_back(values);
    table.line_of_row.push_back(line_no);
    table.column_of_field.push_back(field_columns);
  }
  if (in.bad()) throw InputError(file, line_no, 0, "read error");

  if (!have_columns)
    throw InputError(file, 0, 0,
                     "empty file: expected a header line naming the columns" + required_list);
  if (table.rows.empty())
    throw InputError(file, table.header_line, 0, "no data rows after the header");
  return table;
}

void require_strictly_increasing(const NumericTable& table, std::size_t column_index,
                                 const std::filesystem::path& file) {
  if (column_index >= table.columns.size())
    throw std::out_of_range("require_strictly_increasing: column index out of range");
  for (std::size_t i = 1; i < table.rows.size(); ++i) {
    const double prev = table.rows[i - 1][column_index];
    const double here = table.rows[i][column_index];
    if (!(here > prev)) {
      const int column =
          i < table.column_of_field.size() ? table.column_of_field[i][column_index] : 0;
      throw InputError(file, table.line_of_row[i], column,
                       "column " + in_quotes(table.columns[column_index]) +
                           " must be strictly increasing: " + format_number(here) +
                           " is not greater than " + format_number(prev) + " on line " +
                           std::to_string(table.line_of_row[i - 1]));
    }
  }
}

}  // namespace ascent::io
