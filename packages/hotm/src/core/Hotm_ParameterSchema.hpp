#pragma once
// The valid-parameter description of one XML list: every parameter with its type, unit, default or "required",
// range or allowed values, and a doc string. validate() checks a user's list against it and fills defaults;
// describe() produces the text of `hotm --list-types` and of docs/input_reference.md.
//
// Teuchos::ParameterList is the data container; the checks are ours so that every error names the list path,
// the parameter, what was wrong and what is allowed (Teuchos' own validator messages do not).
#include <Teuchos_ParameterList.hpp>

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Hotm_Error.hpp"

namespace hotm {

enum class ParamType { Double, Int, Bool, String, DoubleArray, StringArray };
const char* paramTypeName(ParamType t);  // as written in XML: "double", "int", "bool", "string", "Array(double)", ...

class ParameterSchema;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::string doc;
  std::string unit;  // SI unit, "-" for dimensionless
  bool required = false;
  bool hasDefault = false;
  double defDouble = 0;
  long long defInt = 0;
  bool defBool = false;
  std::string defString;
  std::vector<double> defDoubleArray;
  std::vector<std::string> defStringArray;
  double minValue = -std::numeric_limits<double>::infinity();
  double maxValue = std::numeric_limits<double>::infinity();
  bool minExclusive = false, maxExclusive = false;
  std::vector<std::string> allowed;  // for strings: the allowed values (empty = any)
  std::size_t minLength = 0;         // for arrays and strings
  std::function<std::string(const Teuchos::ParameterList&)> check;  // extra check on the whole list, "" = fine

  // Fluent setters.
  ParamSpec& withDoc(const std::string& d) { doc = d; return *this; }
  ParamSpec& withUnit(const std::string& u) { unit = u; return *this; }
  ParamSpec& isRequired() { required = true; return *this; }
  ParamSpec& positive() { minValue = 0; minExclusive = true; return *this; }
  ParamSpec& nonNegative() { minValue = 0; minExclusive = false; return *this; }
  ParamSpec& atLeast(double v) { minValue = v; minExclusive = false; return *this; }
  ParamSpec& greaterThan(double v) { minValue = v; minExclusive = true; return *this; }
  ParamSpec& atMost(double v) { maxValue = v; maxExclusive = false; return *this; }
  ParamSpec& lessThan(double v) { maxValue = v; maxExclusive = true; return *this; }
  ParamSpec& oneOf(std::vector<std::string> v) { allowed = std::move(v); return *this; }
  ParamSpec& nonEmpty() { minLength = 1; return *this; }
  ParamSpec& lengthAtLeast(std::size_t n) { minLength = n; return *this; }

  std::string allowedText() const;  // "a double > 0 (kg/m^3)"
  std::string defaultText() const;
};

class ParameterSchema {
 public:
  explicit ParameterSchema(std::string description = "") : description_(std::move(description)) {}

  const std::string& description() const { return description_; }
  void setDescription(const std::string& d) { description_ = d; }

  // Parameters. Without a default the parameter is optional and absent unless set; add isRequired() or a default.
  ParamSpec& addDouble(const std::string& name, const std::string& doc, const std::string& unit);
  ParamSpec& addDouble(const std::string& name, double def, const std::string& doc, const std::string& unit);
  ParamSpec& addInt(const std::string& name, const std::string& doc);
  ParamSpec& addInt(const std::string& name, long long def, const std::string& doc);
  ParamSpec& addBool(const std::string& name, bool def, const std::string& doc);
  ParamSpec& addString(const std::string& name, const std::string& doc);
  ParamSpec& addString(const std::string& name, const std::string& def, const std::string& doc);
  ParamSpec& addDoubleArray(const std::string& name, const std::string& doc, const std::string& unit);
  ParamSpec& addDoubleArray(const std::string& name, std::vector<double> def, const std::string& doc,
                            const std::string& unit);
  ParamSpec& addStringArray(const std::string& name, const std::string& doc);
  ParamSpec& addStringArray(const std::string& name, std::vector<std::string> def, const std::string& doc);

  // A sublist with a fixed name and its own schema. Optional sublists are created empty (then defaulted) if absent.
  void addSublist(const std::string& name, std::shared_ptr<const ParameterSchema> schema, bool required = false);
  // A sublist whose contents belong to another library (Belos, Ifpack2): passed through unvalidated.
  void addPassThroughSublist(const std::string& name, const std::string& doc);
  // Any number of sublists with user-chosen names (materials, heat fluxes, ...): validated by their owner, or,
  // when `each` is given, against that schema.
  void allowNamedSublists(const std::string& doc, std::shared_ptr<const ParameterSchema> each = nullptr) {
    namedSublistsDoc_ = doc;
    namedSublists_ = true;
    namedSchema_ = std::move(each);
  }

  // Checks `list` against the schema; fills defaults, then checks every parameter, a default as a written value
  // (ranges, allowed values and the extra checks, which may compare parameters). Throws InputError naming ctx,
  // the parameter and the problem.
  void validate(Teuchos::ParameterList& list, const InputContext& ctx) const;

  // Human-readable description, one parameter per block, indented by `indent` spaces.
  std::string describe(int indent = 0) const;
  // Markdown table of the parameters (for docs/input_reference.md).
  std::string markdown(const std::string& heading, int level) const;

  const std::vector<ParamSpec>& params() const { return params_; }
  // `first`'s parameters followed by everything of `second` (parameters, sublists; description of `second`).
  static ParameterSchema concatenate(const ParameterSchema& first, const ParameterSchema& second);
  const ParamSpec* find(const std::string& name) const;
  // Schema of a fixed sublist (null if none or pass-through).
  const ParameterSchema* sublistSchema(const std::string& name) const;

 private:
  struct SublistSpec {
    std::string name;
    std::shared_ptr<const ParameterSchema> schema;  // null = pass-through
    std::string doc;
    bool required = false;
  };
  ParamSpec& add(const std::string& name, ParamType t, const std::string& doc, const std::string& unit);
  void checkValue(const ParamSpec& spec, Teuchos::ParameterList& list, const InputContext& ctx) const;
  std::string allowedNames() const;

  std::string description_;
  std::vector<ParamSpec> params_;
  std::vector<SublistSpec> sublists_;
  bool namedSublists_ = false;
  std::string namedSublistsDoc_;
  std::shared_ptr<const ParameterSchema> namedSchema_;
};

// What a module's constructor throws for a bad parameter value (a check the schema cannot express): the registry
// turns it into an InputError with the file, the list path, this parameter and what is allowed.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string parameter, const std::string& problem, std::string allowed = "")
      : std::invalid_argument("'" + parameter + "' " + problem), parameter_(std::move(parameter)), problem_(problem),
        allowed_(std::move(allowed)) {}
  const std::string& parameter() const { return parameter_; }
  const std::string& problem() const { return problem_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string parameter_, problem_, allowed_;
};

// Closest of `candidates` to `word` by edit distance, or "" if none is close: for "did you mean" hints.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace hotm
