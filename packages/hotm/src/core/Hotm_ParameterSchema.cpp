#include "core/Hotm_ParameterSchema.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hotm {

const char* paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Double: return "double";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::String: return "string";
    case ParamType::DoubleArray: return "Array(double)";
    case ParamType::StringArray: return "Array(string)";
  }
  return "?";
}

static std::string fmt(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

static std::string joinQuoted(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", '" : "'") + v[i] + "'";
  return s;
}

std::string ParamSpec::allowedText() const {
  std::string s = std::string("a value of type ") + paramTypeName(type);
  if (type == ParamType::Double || type == ParamType::Int || type == ParamType::DoubleArray) {
    const bool lo = std::isfinite(minValue), hi = std::isfinite(maxValue);
    if (lo && hi)
      s += std::string(" in ") + (minExclusive ? "(" : "[") + fmt(minValue) + ", " + fmt(maxValue) + (maxExclusive ? ")" : "]");
    else if (lo)
      s += std::string(minExclusive ? " > " : " >= ") + fmt(minValue);
    else if (hi)
      s += std::string(maxExclusive ? " < " : " <= ") + fmt(maxValue);
  }
  if (!allowed.empty()) s += ", one of " + joinQuoted(allowed);
  if (minLength > 0 && (type == ParamType::DoubleArray || type == ParamType::StringArray))
    s += ", with at least " + std::to_string(minLength) + " entries";
  if (minLength > 0 && type == ParamType::String) s += ", not empty";
  if (!unit.empty() && unit != "-") s += " (" + unit + ")";
  return s;
}

std::string ParamSpec::defaultText() const {
  if (required) return "required";
  if (!hasDefault) return "optional, no default";
  switch (type) {
    case ParamType::Double: return fmt(defDouble);
    case ParamType::Int: return std::to_string(defInt);
    case ParamType::Bool: return defBool ? "true" : "false";
    case ParamType::String: return "'" + defString + "'";
    case ParamType::DoubleArray: {
      std::string s = "{";
      for (std::size_t i = 0; i < defDoubleArray.size(); ++i) s += (i ? ", " : "") + fmt(defDoubleArray[i]);
      return s + "}";
    }
    case ParamType::StringArray: return "{" + joinQuoted(defStringArray) + "}";
  }
  return "";
}

ParamSpec& ParameterSchema::add(const std::string& name, ParamType t, const std::string& doc, const std::string& unit) {
  for (const auto& p : params_)
    if (p.name == name) throw Error(ExitCode::Internal, "schema declares parameter '" + name + "' twice");
  ParamSpec s;
  s.name = name;
  s.type = t;
  s.doc = doc;
  s.unit = unit;
  params_.push_back(s);
  return params_.back();
}

ParamSpec& ParameterSchema::addDouble(const std::string& n, const std::string& d, const std::string& u) {
  return add(n, ParamType::Double, d, u);
}
ParamSpec& ParameterSchema::addDouble(const std::string& n, double def, const std::string& d, const std::string& u) {
  auto& s = add(n, ParamType::Double, d, u);
  s.hasDefault = true;
  s.defDouble = def;
  return s;
}
ParamSpec& ParameterSchema::addInt(const std::string& n, const std::string& d) { return add(n, ParamType::Int, d, "-"); }
ParamSpec& ParameterSchema::addInt(const std::string& n, long long def, const std::string& d) {
  auto& s = add(n, ParamType::Int, d, "-");
  s.hasDefault = true;
  s.defInt = def;
  return s;
}
ParamSpec& ParameterSchema::addBool(const std::string& n, bool def, const std::string& d) {
  auto& s = add(n, ParamType::Bool, d, "-");
  s.hasDefault = true;
  s.defBool = def;
  return s;
}
ParamSpec& ParameterSchema::addString(const std::string& n, const std::string& d) {
  return add(n, ParamType::String, d, "-");
}
ParamSpec& ParameterSchema::addString(const std::string& n, const std::string& def, const std::string& d) {
  auto& s = add(n, ParamType::String, d, "-");
  s.hasDefault = true;
  s.defString = def;
  return s;
}
ParamSpec& ParameterSchema::addDoubleArray(const std::string& n, const std::string& d, const std::string& u) {
  return add(n, ParamType::DoubleArray, d, u);
}
ParamSpec& ParameterSchema::addDoubleArray(const std::string& n, std::vector<double> def, const std::string& d,
                                           const std::string& u) {
  auto& s = add(n, ParamType::DoubleArray, d, u);
  s.hasDefault = true;
  s.defDoubleArray = std::move(def);
  return s;
}
ParamSpec& ParameterSchema::addStringArray(const std::string& n, const std::string& d) {
  return add(n, ParamType::StringArray, d, "-");
}
ParamSpec& ParameterSchema::addStringArray(const std::string& n, std::vector<std::string> def, const std::string& d) {
  auto& s = add(n, ParamType::StringArray, d, "-");
  s.hasDefault = true;
  s.defStringArray = std::move(def);
  return s;
}

void ParameterSchema::addSublist(const std::string& name, std::shared_ptr<const ParameterSchema> schema, bool required) {
  sublists_.push_back({name, std::move(schema), "", required});
}
void ParameterSchema::addPassThroughSublist(const std::string& name, const std::string& doc) {
  sublists_.push_back({name, nullptr, doc, false});
}

ParameterSchema ParameterSchema::concatenate(const ParameterSchema& first, const ParameterSchema& second) {
  ParameterSchema s = second;
  s.params_ = first.params_;
  for (const auto& p : second.params_) {
    for (const auto& q : first.params_)
      if (q.name == p.name) throw Error(ExitCode::Internal, "schema declares parameter '" + p.name + "' twice");
    s.params_.push_back(p);
  }
  s.sublists_ = first.sublists_;
  s.sublists_.insert(s.sublists_.end(), second.sublists_.begin(), second.sublists_.end());
  return s;
}

const ParameterSchema* ParameterSchema::sublistSchema(const std::string& name) const {
  for (const auto& s : sublists_)
    if (s.name == name) return s.schema.get();
  return nullptr;
}

const ParamSpec* ParameterSchema::find(const std::string& name) const {
  for (const auto& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

std::string ParameterSchema::allowedNames() const {
  std::vector<std::string> names;
  for (const auto& p : params_) names.push_back(p.name);
  for (const auto& s : sublists_) names.push_back(s.name + " (sublist)");
  std::string s = names.empty() ? std::string("no parameters") : "the parameters " + joinQuoted(names);
  if (namedSublists_) s += (names.empty() ? "; " : "; and ") + std::string("named sublists (") + namedSublistsDoc_ + ")";
  return s;
}

static std::string entryTypeName(const Teuchos::ParameterEntry& e) {
  if (e.isType<double>()) return "double";
  if (e.isType<int>()) return "int";
  if (e.isType<long long>()) return "long long";
  if (e.isType<bool>()) return "bool";
  if (e.isType<std::string>()) return "string";
  if (e.isType<Teuchos::Array<double>>()) return "Array(double)";
  if (e.isType<Teuchos::Array<int>>()) return "Array(int)";
  if (e.isType<Teuchos::Array<std::string>>()) return "Array(string)";
  if (e.isList()) return "ParameterList";
  return e.getAny(false).typeName();
}

static void rangeCheck(const ParamSpec& spec, double v, const InputContext& ctx, const std::string& what) {
  if (!std::isfinite(v))
    throw InputError(ctx, spec.name, what + " is not a finite number", spec.allowedText());
  const bool lowOk = spec.minExclusive ? v > spec.minValue : v >= spec.minValue;
  const bool highOk = spec.maxExclusive ? v < spec.maxValue : v <= spec.maxValue;
  if (!lowOk || !highOk) throw InputError(ctx, spec.name, what + " " + fmt(v) + " is out of range", spec.allowedText());
}

void ParameterSchema::checkValue(const ParamSpec& spec, Teuchos::ParameterList& list, const InputContext& ctx) const {
  Teuchos::ParameterEntry& e = list.getEntry(spec.name);
  const std::string have = entryTypeName(e);
  auto typeError = [&]() {
    throw InputError(ctx, spec.name, "has type '" + have + "' but must be '" + paramTypeName(spec.type) + "'",
                     spec.allowedText());
  };
  switch (spec.type) {
    case ParamType::Double: {
      double v;
      if (e.isType<double>()) v = e.getValue<double>(nullptr);
      else if (e.isType<int>()) { v = e.getValue<int>(nullptr); list.set(spec.name, v, spec.doc); }
      else if (e.isType<long long>()) { v = double(e.getValue<long long>(nullptr)); list.set(spec.name, v, spec.doc); }
      else typeError();
      rangeCheck(spec, list.get<double>(spec.name), ctx, "value");
      break;
    }
    case ParamType::Int: {
      long long v;
      if (e.isType<int>()) v = e.getValue<int>(nullptr);
      else if (e.isType<long long>()) {
        v = e.getValue<long long>(nullptr);
        if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min())
          throw InputError(ctx, spec.name, "value " + std::to_string(v) + " does not fit in an int", spec.allowedText());
        list.set(spec.name, int(v), spec.doc);
      } else typeError();
      rangeCheck(spec, double(list.get<int>(spec.name)), ctx, "value");
      break;
    }
    case ParamType::Bool:
      if (!e.isType<bool>()) typeError();
      break;
    case ParamType::String: {
      if (!e.isType<std::string>()) typeError();
      const std::string& v = e.getValue<std::string>(nullptr);
      if (spec.minLength > 0 && v.empty()) throw InputError(ctx, spec.name, "is empty", spec.allowedText());
      if (!spec.allowed.empty() && std::find(spec.allowed.begin(), spec.allowed.end(), v) == spec.allowed.end()) {
        std::string hint = closestMatch(v, spec.allowed);
        throw InputError(ctx, spec.name, "value '" + v + "' is not allowed" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
                         spec.allowedText());
      }
      break;
    }
    case ParamType::DoubleArray: {
      if (e.isType<Teuchos::Array<int>>()) {
        Teuchos::Array<int> a = e.getValue<Teuchos::Array<int>>(nullptr);
        Teuchos::Array<double> d(a.begin(), a.end());
        list.set(spec.name, d, spec.doc);
      } else if (!e.isType<Teuchos::Array<double>>()) typeError();
      const auto& a = list.get<Teuchos::Array<double>>(spec.name);
      if (a.size() < Teuchos::Array<double>::size_type(spec.minLength))
        throw InputError(ctx, spec.name, "has " + std::to_string(a.size()) + " entries", spec.allowedText());
      for (std::size_t i = 0; i < std::size_t(a.size()); ++i) rangeCheck(spec, a[i], ctx, "entry " + std::to_string(i) + " =");
      break;
    }
    case ParamType::StringArray: {
      if (!e.isType<Teuchos::Array<std::string>>()) typeError();
      const auto& a = list.get<Teuchos::Array<std::string>>(spec.name);
      if (a.size() < Teuchos::Array<std::string>::size_type(spec.minLength))
        throw InputError(ctx, spec.name, "has " + std::to_string(a.size()) + " entries", spec.allowedText());
      for (const auto& s : a) {
        if (!spec.allowed.empty() && std::find(spec.allowed.begin(), spec.allowed.end(), s) == spec.allowed.end())
          throw InputError(ctx, spec.name, "entry '" + s + "' is not allowed", spec.allowedText());
      }
      break;
    }
  }
  if (spec.check) {
    const std::string msg = spec.check(list);
    if (!msg.empty()) throw InputError(ctx, spec.name, msg, spec.allowedText());
  }
}

namespace {
// The "problem:" line of an InputError's message.
std::string firstProblem(const std::string& message) {
  const std::string key = "problem:   ";
  const auto i = message.find(key);
  if (i == std::string::npos) return message;
  const auto j = message.find('\n', i);
  return message.substr(i + key.size(), j == std::string::npos ? std::string::npos : j - i - key.size());
}
}  // namespace

void ParameterSchema::validate(Teuchos::ParameterList& list, const InputContext& ctx) const {
  // 1. Every entry the user wrote must be known.
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    const Teuchos::ParameterEntry& e = list.entry(it);
    if (e.isList()) {
      bool known = namedSublists_;
      for (const auto& s : sublists_) known = known || s.name == name;
      if (!known) {
        std::vector<std::string> cands;
        for (const auto& s : sublists_) cands.push_back(s.name);
        const std::string hint = closestMatch(name, cands);
        throw InputError(ctx, name, "unknown sublist" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
                         allowedNames());
      }
      continue;
    }
    if (!find(name)) {
      std::vector<std::string> cands;
      for (const auto& p : params_) cands.push_back(p.name);
      const std::string hint = closestMatch(name, cands);
      bool isSublistName = false;
      for (const auto& s : sublists_) isSublistName = isSublistName || s.name == name;
      throw InputError(ctx, name,
                       isSublistName ? std::string("must be a sublist (<ParameterList name=\"") + name + "\">), not a parameter"
                                     : "unknown parameter" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
                       allowedNames());
    }
  }
  // 2. Each declared parameter: required present, type and range, defaults filled.
  std::vector<const ParamSpec*> defaulted;
  for (const auto& spec : params_) {
    if (list.isParameter(spec.name)) {
      checkValue(spec, list, ctx);
      continue;
    }
    if (spec.required)
      throw InputError(ctx, spec.name, "missing required parameter (" + spec.doc + ")", spec.allowedText());
    if (!spec.hasDefault) continue;
    switch (spec.type) {
      case ParamType::Double: list.set(spec.name, spec.defDouble, spec.doc); break;
      case ParamType::Int: list.set(spec.name, int(spec.defInt), spec.doc); break;
      case ParamType::Bool: list.set(spec.name, spec.defBool, spec.doc); break;
      case ParamType::String: list.set(spec.name, spec.defString, spec.doc); break;
      case ParamType::DoubleArray:
        list.set(spec.name, Teuchos::Array<double>(spec.defDoubleArray.begin(), spec.defDoubleArray.end()), spec.doc);
        break;
      case ParamType::StringArray:
        list.set(spec.name, Teuchos::Array<std::string>(spec.defStringArray.begin(), spec.defStringArray.end()), spec.doc);
        break;
    }
    defaulted.push_back(&spec);
  }
  // The defaults pass the same checks, once all are filled (an extra check may compare a default with another
  // parameter).
  for (const ParamSpec* spec : defaulted) {
    try {
      checkValue(*spec, list, ctx);
    } catch (const InputError& e) {
      throw InputError(ctx, spec->name, "its default " + spec->defaultText() + " does not fit the other parameters: " +
                                            firstProblem(e.what()), spec->allowedText());
    }
  }
  // 3. Named sublists with a common schema, then fixed sublists.
  if (namedSchema_)
    for (auto it = list.begin(); it != list.end(); ++it) {
      const std::string& name = list.name(it);
      bool fixedName = false;
      for (const auto& s : sublists_) fixedName = fixedName || s.name == name;
      if (list.entry(it).isList() && !fixedName) namedSchema_->validate(list.sublist(name), ctx.child(name));
    }
  for (const auto& s : sublists_) {
    if (!s.schema) continue;  // pass-through
    if (!list.isSublist(s.name)) {
      if (s.required) throw InputError(ctx, s.name, "missing required sublist", "a <ParameterList name=\"" + s.name + "\">");
    }
    s.schema->validate(list.sublist(s.name), ctx.child(s.name));
  }
}

std::string ParameterSchema::describe(int indent) const {
  const std::string pad(indent, ' ');
  std::ostringstream os;
  for (const auto& p : params_) {
    os << pad << "\"" << p.name << "\" (" << paramTypeName(p.type);
    if (!p.unit.empty() && p.unit != "-") os << ", " << p.unit;
    os << ", " << p.defaultText() << ")\n";
    os << pad << "    " << p.doc << "\n";
    os << pad << "    allowed: " << p.allowedText() << "\n";
  }
  for (const auto& s : sublists_) {
    os << pad << "sublist \"" << s.name << "\"";
    if (!s.schema) {
      os << " (passed through): " << s.doc << "\n";
    } else {
      os << (s.schema->description().empty() ? "" : ": " + s.schema->description()) << "\n";
      os << s.schema->describe(indent + 4);
    }
  }
  if (namedSublists_) {
    os << pad << "named sublists: " << namedSublistsDoc_ << "\n";
    if (namedSchema_) os << namedSchema_->describe(indent + 4);
  }
  return os.str();
}

static std::string mdEscape(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string ParameterSchema::markdown(const std::string& heading, int level) const {
  std::ostringstream os;
  os << std::string(level, '#') << " " << heading << "\n\n";
  if (!description_.empty()) os << description_ << "\n\n";
  if (!params_.empty()) {
    os << "| parameter | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    for (const auto& p : params_)
      os << "| `" << p.name << "` | " << paramTypeName(p.type) << " | " << (p.unit.empty() ? "-" : p.unit) << " | "
         << mdEscape(p.defaultText()) << " | " << mdEscape(p.allowedText()) << " | " << mdEscape(p.doc) << " |\n";
    os << "\n";
  }
  for (const auto& s : sublists_) {
    if (!s.schema)
      os << "Sublist `" << s.name << "`: passed through. " << s.doc << "\n\n";
    else
      os << s.schema->markdown("Sublist `" + s.name + "`", level + 1);
  }
  if (namedSublists_) {
    os << "Named sublists: " << namedSublistsDoc_ << "\n\n";
    if (namedSchema_) os << namedSchema_->markdown("Each named sublist", level + 1);
  }
  return os.str();
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  auto lower = [](std::string s) {
    for (auto& c : s) c = char(std::tolower((unsigned char)c));
    return s;
  };
  const std::string w = lower(word);
  std::string best;
  std::size_t bestD = std::string::npos;
  for (const auto& c0 : candidates) {
    const std::string c = lower(c0);
    std::vector<std::size_t> prev(c.size() + 1), cur(c.size() + 1);
    for (std::size_t j = 0; j <= c.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= w.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (w[i - 1] == c[j - 1] ? 0 : 1)});
      std::swap(prev, cur);
    }
    if (prev[c.size()] < bestD) {
      bestD = prev[c.size()];
      best = c0;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, w.size() / 3);
  return bestD <= limit ? best : std::string();
}

}  // namespace hotm
