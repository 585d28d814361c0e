#pragma once
// Per-material-point state, registered by name beside the nodal fields (parallel/Hotm_NodalFields). A field is a
// flat array of `components` doubles per point; flags say whether output writes it, whether a restart needs it,
// and whether it keeps an old copy (its value at t_n) for the step. Output and restart iterate the registered
// fields, so no list of point fields is written by hand anywhere. Stress models declare their internal variables
// (plastic deformation, equivalent plastic strain, ...) here.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace hotm {

enum PointFieldFlag : unsigned {
  kPointOutput = 1u,   // written to every snapshot
  kPointRestart = 2u,  // needed to restart a run
  kPointKeepOld = 4u,  // keeps its value at t_n (old()) beside the current one
};

struct PointFieldSpec {
  std::string name;                // snake_case, as written to output
  int components = 1;
  std::vector<double> initial;     // one value per component (empty: zeros)
  unsigned flags = kPointOutput | kPointRestart;
  std::string unit;                // SI unit ("-" for none)
  std::string doc;                 // one line for the docs
};

class PointFields {
 public:
  // Registers a field (or checks that an earlier registration of the same name agrees in components) and
  // sizes it to the current point count, filled with its initial value.
  void add(const PointFieldSpec& spec);
  // A field whose storage another owner keeps (the discretization's geometry: volume, F, ...): registered so
  // that output and restart iterate it with the rest; data() reads the owner's array, which must outlive this.
  void addView(const PointFieldSpec& spec, std::vector<double>* storage);
  bool has(const std::string& name) const { return index_.count(name) != 0; }
  void resize(std::size_t points);
  std::size_t points() const { return points_; }

  double* data(const std::string& name);
  const double* data(const std::string& name) const;
  // The value at t_n (kPointKeepOld fields only).
  double* old(const std::string& name);
  const double* old(const std::string& name) const;
  int components(const std::string& name) const;
  const PointFieldSpec& spec(const std::string& name) const;

  // In registration order.
  std::vector<std::string> names() const;
  std::vector<std::string> names(unsigned withFlags) const;

  // End of an accepted step: old <- current for every kPointKeepOld field.
  void commitStep();
  // A rejected step: current <- old.
  void restoreStep();

 private:
  struct Field {
    PointFieldSpec spec;
    std::vector<double> now, before;
    std::vector<double>* view = nullptr;  // external storage (addView)
    std::vector<double>& cur() { return view ? *view : now; }
    const std::vector<double>& cur() const { return view ? *view : now; }
  };
  Field& get(const std::string& name);
  const Field& get(const std::string& name) const;
  std::vector<Field> fields_;
  std::map<std::string, std::size_t> index_;
  std::size_t points_ = 0;
};

}  // namespace hotm
