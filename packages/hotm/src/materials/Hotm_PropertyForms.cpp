#include "materials/Hotm_PropertyForms.hpp"

#include <Teuchos_Array.hpp>

#include <cctype>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hotm {
namespace {

std::string fmt(double v) { return numberText(v); }

ParamSpec& withRange(ParamSpec& spec, PropertyRange range) {
  if (range == PropertyRange::Positive) return spec.positive();
  if (range == PropertyRange::NonNegative) return spec.nonNegative();
  return spec;
}

}  // namespace

void addPropertyForms(ParameterSchema& s, const std::string& name, const std::string& what, const std::string& unit,
                      bool required, PropertyRange range) {
  const std::string forms = " Give exactly one of '" + name + "', '" + name + " Temperatures' with '" + name +
                            " Values', or '" + name + " File'" + (required ? "." : ", or none.");
  std::string capitalised = what;
  capitalised[0] = char(std::toupper(static_cast<unsigned char>(capitalised[0])));
  withRange(s.addDouble(name, capitalised + ", constant." + forms, unit), range);
  s.addDoubleArray(name + " Temperatures",
                   "Temperatures of the table of " + what + ", strictly increasing; piecewise-linear in between, "
                   "constant beyond the first and last point." + forms, "K")
      .positive()
      .nonEmpty();
  withRange(s.addDoubleArray(name + " Values", capitalised + " at each of '" + name + " Temperatures'." + forms, unit),
            range)
      .nonEmpty();
  s.addString(name + " File",
              "CSV file with the table of " + what + " (" + unit + "): a header line, then one 'T,value' line per "
              "point (T in K, strictly increasing); '#' lines are comments. An absolute path, or relative to the "
              "directory of the XML input file." + forms);
}

std::optional<PropertyTable> readProperty(const Teuchos::ParameterList& p, const std::string& name, bool required,
                                          const InputContext& ctx, PropertyRange range) {
  const std::string tName = name + " Temperatures", vName = name + " Values", fName = name + " File";
  const bool hasConst = p.isParameter(name), hasT = p.isParameter(tName), hasV = p.isParameter(vName),
             hasFile = p.isParameter(fName);
  if (hasT != hasV)
    throw std::invalid_argument("'" + (hasT ? tName : vName) + "' is given without '" + (hasT ? vName : tName) +
                                "': a table needs both");
  std::vector<std::string> given;
  if (hasConst) given.push_back("'" + name + "'");
  if (hasT) given.push_back("'" + tName + "' with '" + vName + "'");
  if (hasFile) given.push_back("'" + fName + "'");
  const std::string choices = "'" + name + "' (a constant), '" + tName + "' with '" + vName + "' (a table), or '" +
                              fName + "' (a CSV file)";
  if (given.size() > 1) {
    std::string list;
    for (std::size_t i = 0; i < given.size(); ++i) list += (i ? " and " : "") + given[i];
    throw std::invalid_argument(name + " is given in more than one form (" + list + "); give exactly one of " +
                                choices);
  }
  if (given.empty()) {
    if (required) throw std::invalid_argument("missing " + name + ": give " + choices);
    return std::nullopt;
  }
  if (hasConst) return PropertyTable::constant(p.get<double>(name));
  if (hasT) {
    const auto& t = p.get<Teuchos::Array<double>>(tName);
    const auto& v = p.get<Teuchos::Array<double>>(vName);
    try {
      return PropertyTable(std::vector<double>(t.begin(), t.end()), std::vector<double>(v.begin(), v.end()));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("'" + tName + "' / '" + vName + "': " + e.what());
    }
  }
  try {
    PropertyTable table = PropertyTable::fromCsvFile(ctx.resolve(p.get<std::string>(fName)));
    // The schema's range check covers the XML forms only; file values are checked here.
    if (range == PropertyRange::Positive && !(table.minValue() > 0))
      throw std::invalid_argument("values must be positive, but the smallest is " + fmt(table.minValue()));
    if (range == PropertyRange::NonNegative && !(table.minValue() >= 0))
      throw std::invalid_argument("values must be non-negative, but the smallest is " + fmt(table.minValue()));
    return table;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("'" + fName + "': " + e.what());
  }
}

}  // namespace hotm
