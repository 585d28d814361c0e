#pragma once
// A temperature-dependent property in its three input forms, shared by the materials and the stress models:
// "<Name>" (a constant), "<Name> Temperatures" + "<Name> Values" (an XML table), or "<Name> File" (a CSV file),
// read into a PropertyTable (materials/Hotm_PropertyTable.hpp). Exactly one form may be given.
#include <Teuchos_ParameterList.hpp>

#include <optional>
#include <string>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_ParameterSchema.hpp"
#include "materials/Hotm_PropertyTable.hpp"

namespace hotm {

// The values a property may take (checked by the schema for the XML forms, by readProperty for a file).
enum class PropertyRange { Positive, NonNegative, Any };

// Adds the three forms of property `name` (`what` is its description, lower case) to the schema.
void addPropertyForms(ParameterSchema& s, const std::string& name, const std::string& what, const std::string& unit,
                      bool required, PropertyRange range = PropertyRange::Positive);

// Reads the form given (none: nullopt, or an error if required). Errors are std::invalid_argument naming the
// parameter; relative file names are resolved against the input file's directory.
std::optional<PropertyTable> readProperty(const Teuchos::ParameterList& p, const std::string& name, bool required,
                                          const InputContext& ctx, PropertyRange range = PropertyRange::Positive);

}  // namespace hotm
