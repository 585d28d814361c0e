#pragma once
// Nodal fields in Tpetra MultiVectors (one column per component), each with an owned and an overlap copy.
// updateGhosts() copies owned values to the ghost copies (Import, INSERT); sumIntoOwners() adds the values
// that ranks accumulated on their ghost copies into the owners (the same Import in reverse, ADD), which is how
// material points contribute to nodes they do not own (forces, masses, heat).
#include <Teuchos_RCP.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/Hotm_Types.hpp"

namespace hotm {

struct LocalDiscretization;

class NodalFields {
 public:
  explicit NodalFields(const LocalDiscretization& d);

  // Registers a field initialised to zero; `output` = written by the field writers, `restart` = saved in
  // checkpoints (scratch that every step overwrites before reading it needs neither).
  void add(const std::string& name, int components, bool output = true, bool restart = true);
  bool has(const std::string& name) const { return fields_.count(name) > 0; }
  int components(const std::string& name) const;

  mv_t& owned(const std::string& name);
  mv_t& overlap(const std::string& name);

  void updateGhosts(const std::string& name);   // owned -> overlap (INSERT)
  // After the overlap map changed (new ghosts): new overlap copies, filled from the owners.
  void rebuildOverlap();
  void sumIntoOwners(const std::string& name);  // overlap -> owned (ADD into owners; owned entries included)

  // Interleaved copy of the owned values (components per node) for output, and the names of output fields.
  std::vector<double> ownedInterleaved(const std::string& name);
  std::vector<std::string> outputNames() const;
  std::vector<std::string> restartNames() const;
  // Values of the owned nodes, interleaved, written back (restart) and the ghosts updated.
  void setOwnedInterleaved(const std::string& name, const std::vector<double>& values);

  // Per-owned-node state that another owner keeps outside the MultiVectors (a solver's history, a warm start,
  // the ghost layer's reference positions): registered here so that checkpoints iterate it with the fields.
  // save fills `components` values per owned node, interleaved; load gets the same layout back.
  struct State {
    std::string name;
    int components = 1;
    std::function<void(std::vector<double>&)> save;
    std::function<void(const std::vector<double>&)> load;
  };
  void addState(State s);
  const std::vector<State>& states() const { return states_; }

 private:
  struct Field {
    int components = 1;
    bool output = true, restart = true;
    Teuchos::RCP<mv_t> owned, overlap;
  };
  Field& get(const std::string& name);
  const LocalDiscretization& d_;
  std::map<std::string, Field> fields_;
  std::vector<std::string> order_;
  std::vector<State> states_;
};

}  // namespace hotm
