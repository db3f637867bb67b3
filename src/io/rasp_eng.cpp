#include "ascent/io/rasp_eng.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <system_error>

#include "ascent/io/input_error.hpp"
#include "ascent/math/number_text.hpp"
#include "ascent/io/text_file.hpp"

namespace ascent::io {

namespace {

constexpr std::string_view kHeaderLayout =
    "(name diameter_mm length_mm delays propellant_mass_kg total_mass_kg manufacturer)";
constexpr std::array<const char*, 7> kHeaderFieldNames = {
    "name",          "diameter_mm", "length_mm", "delays", "propellant_mass_kg",
    "total_mass_kg", "manufacturer"};

struct Field {
  std::string_view text;
  int column = 0;  // 1-based column of the first character
};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The part of a line before any ';' comment.
std::string_view strip_comment(std::string_view line) {
  const std::size_t semicolon = line.find(';');
  return semicolon == std::string_view::npos ? line : line.substr(0, semicolon);
}

// Splits a comment-free line on runs of blanks. Columns are 1-based positions in the line.
std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    fields.push_back({line.substr(start, i - start), static_cast<int>(start + 1)});
  }
  return fields;
}

// 1-based column just after the last field: where a missing field would have to start.
int column_after(const std::vector<Field>& fields) {
  const Field& last = fields.back();
  return last.column + static_cast<int>(last.text.size());
}

std::string quoted(std::string_view s) { return quoted_input(s); }

// Parses a whole field as a finite double, or throws InputError at the field saying what was
// wrong. `what` names the quantity ("time_s", "header field diameter_mm").
double parse_number(const std::filesystem::path& file, int line_no, const Field& field,
                    const std::string& what) {
  std::string_view t = field.text;
  // NOTE: std::from_chars rejects a leading '+', which people do write ("+1.5e3"); accept it, but
  // only directly before a digit or a decimal point ("+-1" and "+" stay errors).
  bool plus_ok = true;
  if (!t.empty() && t.front() == '+') {
    t.remove_prefix(1);
    plus_ok = !t.empty() && (t.front() == '.' || (t.front() >= '0' && t.front() <= '9'));
  }
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  const bool whole = r.ptr == t.data() + t.size();
  if (plus_ok && whole && r.ec == std::errc() && std::isfinite(v)) return v;
  if (plus_ok && whole && (r.ec == std::errc::result_out_of_range || r.ec == std::errc()))
    // NaN, "inf", "infinity", or a number beyond the range of a double (1e999).
    throw InputError(file, line_no, field.column,
                     "expected a finite number for " + what + ", found " + quoted(field.text));
  throw InputError(file, line_no, field.column,
                   "expected a number for " + what + ", found " + quoted(field.text));
}

void parse_header(const std::filesystem::path& file, int line_no, const std::vector<Field>& fields,
                  RaspMotor& motor) {
  if (fields.size() < kHeaderFieldNames.size())
    throw InputError(file, line_no, column_after(fields),
                     "expected 7 header fields " + std::string(kHeaderLayout) + ", found " +
                         std::to_string(fields.size()) + ": missing " +
                         kHeaderFieldNames[fields.size()]);
  if (fields.size() > kHeaderFieldNames.size())
    throw InputError(file, line_no, fields[kHeaderFieldNames.size()].column,
                     "expected 7 header fields " + std::string(kHeaderLayout) + ", found " +
                         std::to_string(fields.size()));

  // Diameter, length and the two masses: finite numbers, not negative.
  std::array<double, 7> value{};
  for (std::size_t i : {1u, 2u, 4u, 5u}) {
    const std::string what = std::string("header field ") + kHeaderFieldNames[i];
    value[i] = parse_number(file, line_no, fields[i], what);
    if (value[i] < 0.0)
      throw InputError(file, line_no, fields[i].column,
                       what + " must not be negative, found " + format_number(value[i]));
  }
  if (value[5] < value[4])
    throw InputError(file, line_no, fields[5].column,
                     "header field total_mass_kg (" + format_number(value[5]) +
                         ") must not be less than propellant_mass_kg (" + format_number(value[4]) +
                         "): the total mass is the loaded motor, propellant included");

  motor.name = std::string(fields[0].text);
  motor.diameter_m = value[1] / 1000.0;
  motor.length_m = value[2] / 1000.0;
  motor.delays = std::string(fields[3].text);
  motor.propellant_mass_kg = value[4];
  motor.total_mass_kg = value[5];
  motor.manufacturer = std::string(fields[6].text);
}

}  // namespace

double RaspMotor::total_impulse_Ns() const noexcept {
  double impulse = 0.0;
  for (std::size_t i = 1; i < time_s.size() && i < thrust_N.size(); ++i)
    impulse += 0.5 * (thrust_N[i - 1] + thrust_N[i]) * (time_s[i] - time_s[i - 1]);
  return impulse;
}

double RaspMotor::burn_time_s() const noexcept { return time_s.empty() ? 0.0 : time_s.back(); }

RaspMotor read_rasp_eng(const std::filesystem::path& file) {
  const std::string content = read_text_file(file);

  std::string_view rest = content;
  // A UTF-8 byte-order mark is invisible to the user: columns count from after it.
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);

  RaspMotor motor;
  int line_no = 0;
  int header_line = 0;
  int previous_line = 0;    // line of the previous data point, for messages
  int previous_column = 0;  // column of its time
  while (!rest.empty()) {
    const std::size_t newline = rest.find('\n');
    std::string_view line = rest.substr(0, newline);
    rest = newline == std::string_view::npos ? std::string_view() : rest.substr(newline + 1);
    ++line_no;

    const std::vector<Field> fields = split_fields(strip_comment(line));
    if (fields.empty()) continue;  // blank or comment-only

    if (header_line == 0) {
      parse_header(file, line_no, fields, motor);
      header_line = line_no;
      continue;
    }

    if (fields.size() != 2) {
      const int column = fields.size() > 2 ? fields[2].column : column_after(fields);
      std::string message =
          "expected 2 fields (time_s thrust_N), found " + std::to_string(fields.size());
      if (fields.size() == kHeaderFieldNames.size())
        message += " (a second motor header? a file holds one motor)";
      throw InputError(file, line_no, column, message);
    }
    const double t = parse_number(file, line_no, fields[0], "time_s");
    const double thrust = parse_number(file, line_no, fields[1], "thrust_N");
    if (t < 0.0)
      throw InputError(file, line_no, fields[0].column,
                       "time_s must not be negative, found " + format_number(t));
    if (!motor.time_s.empty() && !(t > motor.time_s.back()))
      throw InputError(file, line_no, fields[0].column,
                       "time_s must be strictly increasing: " + format_number(t) +
                           " is not greater than the previous time " +
                           format_number(motor.time_s.back()) + " on line " +
                           std::to_string(previous_line));
    if (thrust < 0.0)
      throw InputError(file, line_no, fields[1].column,
                       "thrust_N must not be negative, found " + format_number(thrust));
    motor.time_s.push_back(t);
    motor.thrust_N.push_back(thrust);
    previous_line = line_no;
    previous_column = fields[0].column;
  }

  if (header_line == 0)
    throw InputError(file, 0, 0,
                     "empty file: expected a RASP header line " + std::string(kHeaderLayout));
  if (motor.time_s.empty())
    throw InputError(file, header_line, 0,
                     "no data points after the header: expected lines 'time_s thrust_N'");
  if (motor.time_s.back() <= 0.0)
    // Times strictly increase from 0, so this is a curve of the single point (0, thrust).
    throw InputError(file, previous_line, previous_column,
                     "the thrust curve ends at time 0: the last point's time is the burn time and "
                     "must be positive");

  // The RASP convention: an implicit (0 s, 0 N) point at ignition.
  if (motor.time_s.front() > 0.0) {
    motor.time_s.insert(motor.time_s.begin(), 0.0);
    motor.thrust_N.insert(motor.thrust_N.begin(), 0.0);
  }
  return motor;
}

}  // namespace ascent::io
