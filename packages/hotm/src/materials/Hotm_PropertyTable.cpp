#include "materials/Hotm_PropertyTable.hpp"

#include "core/Hotm_Error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace hotm {

namespace {

std::string fmt(double v) { return numberText(v); }

// Checks a table; `where(i)` names entry i for the messages ("entry 3", or "line 7 of 'cp.csv'").
template <class Where>
void checkTable(const std::vector<double>& t, const std::vector<double>& y, Where where) {
  if (t.size() != y.size())
    throw std::invalid_argument("the table has " + std::to_string(t.size()) + " temperatures but " +
                                std::to_string(y.size()) + " values (they must pair up one to one)");
  if (t.empty()) throw std::invalid_argument("the table is empty (it needs at least one point)");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) throw std::invalid_argument(where(i) + ": temperature " + fmt(t[i]) + " is not finite");
    if (!std::isfinite(y[i])) throw std::invalid_argument(where(i) + ": value " + fmt(y[i]) + " is not finite");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw std::invalid_argument("temperatures must be strictly increasing, but " + where(i) + " (T = " + fmt(t[i]) +
                                  " K) is not greater than " + where(i - 1) + " (T = " + fmt(t[i - 1]) + " K)");
  }
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Parses the whole of `s` (after trimming) as one number; locale-independent.
bool parseNumber(const std::string& field, double& v) {
  const std::string s = trim(field);
  if (s.empty()) return false;
  const char* first = s.data();
  if (*first == '+') ++first;  // from_chars does not take a leading '+'
  const auto r = std::from_chars(first, s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool parsePair(const std::string& line, double& a, double& b) {
  const auto comma = line.find(',');
  if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos) return false;
  return parseNumber(line.substr(0, comma), a) && parseNumber(line.substr(comma + 1), b);
}

}  // namespace

PropertyTable::PropertyTable(std::vector<double> temperatures, std::vector<double> values)
    : t_(std::move(temperatures)), y_(std::move(values)) {
  checkTable(t_, y_, [](std::size_t i) { return "entry " + std::to_string(i); });
  cumulative_.assign(t_.size(), 0.0);
  for (std::size_t i = 1; i < t_.size(); ++i)
    cumulative_[i] = cumulative_[i - 1] + 0.5 * (t_[i] - t_[i - 1]) * (y_[i] + y_[i - 1]);
}

PropertyTable PropertyTable::constant(double value) { return PropertyTable({0.0}, {value}); }

PropertyTable PropertyTable::fromCsvFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::string where;
    if (!std::filesystem::path(path).is_absolute()) {
      std::error_code ec;
      where = " (a relative path is taken from the working directory '" +
              std::filesystem::current_path(ec).string() + "')";
    }
    throw std::invalid_argument("cannot open the property table file '" + path + "'" + where);
  }
  std::vector<double> t, y;
  std::vector<std::size_t> lineOf;
  bool haveHeader = false;
  std::string raw;
  std::size_t lineNo = 0;
  const std::string file = "'" + path + "'";
  while (std::getline(in, raw)) {
    ++lineNo;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    double a = 0, b = 0;
    const bool numbers = parsePair(line, a, b);
    if (!haveHeader) {
      if (numbers)
        throw std::invalid_argument(file + " line " + std::to_string(lineNo) +
                                    ": expected a header line such as 'T,value' before the data, found numbers");
      haveHeader = true;
      continue;
    }
    if (!numbers)
      throw std::invalid_argument(file + " line " + std::to_string(lineNo) +
                                  ": expected 'T,value' (two numbers separated by one comma), found '" + line + "'");
    t.push_back(a);
    y.push_back(b);
    lineOf.push_back(lineNo);
  }
  if (in.bad()) throw std::invalid_argument("cannot read the property table file " + file);
  if (t.empty())
    throw std::invalid_argument(file + " holds no data: it needs a header line and at least one 'T,value' line");
  // Check here with line numbers; the constructor's check then passes.
  checkTable(t, y, [&](std::size_t i) { return "line " + std::to_string(lineOf[i]) + " of " + file; });
  return PropertyTable(std::move(t), std::move(y));
}

std::size_t PropertyTable::piece(double T) const {
  return std::size_t(std::upper_bound(t_.begin(), t_.end(), T) - t_.begin());
}

double PropertyTable::value(double T) const {
  if (std::isnan(T)) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t p = piece(T), n = t_.size();
  if (p == 0) return y_.front();
  if (p == n) return y_.back();
  const double w = (T - t_[p - 1]) / (t_[p] - t_[p - 1]);
  return y_[p - 1] + w * (y_[p] - y_[p - 1]);
}

double PropertyTable::derivative(double T) const {
  if (std::isnan(T)) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t p = piece(T);
  if (p == 0 || p == t_.size()) return 0.0;
  return (y_[p] - y_[p - 1]) / (t_[p] - t_[p - 1]);
}

double PropertyTable::integral(double T0, double T1) const {
  if (std::isnan(T0) || std::isnan(T1)) return std::numeric_limits<double>::quiet_NaN();
  if (T1 < T0) return -integral(T1, T0);
  if (T0 == T1) return 0.0;
  // y is linear on each piece, so the trapezoid rule is exact there; whole segments come from cumulative_.
  const std::size_t p0 = piece(T0), p1 = piece(T1);
  if (p0 == p1) return 0.5 * (T1 - T0) * (value(T0) + value(T1));
  // p0 < p1, so piece p0 ends at T_{p0} and piece p1 starts at T_{p1-1}.
  const double right = t_[p0], left = t_[p1 - 1];
  return 0.5 * (right - T0) * (value(T0) + y_[p0]) + (cumulative_[p1 - 1] - cumulative_[p0]) +
         0.5 * (T1 - left) * (y_[p1 - 1] + value(T1));
}

double PropertyTable::minValue() const { return *std::min_element(y_.begin(), y_.end()); }
double PropertyTable::maxValue() const { return *std::max_element(y_.begin(), y_.end()); }

}  // namespace hotm
