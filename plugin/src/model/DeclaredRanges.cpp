#include "rotordrop/model/DeclaredRanges.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "DescriptionLists.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/Quantity.h"

namespace rotordrop {
namespace {

std::string shownValue(double value_si, QuantityKind kind) {
  if (!std::isfinite(value_si)) {
    std::ostringstream text;
    text << value_si;
    return text.str();
  }
  return formatQuantity(value_si, kind);
}

}  // namespace

void requireDeclaredRanges(std::type_index owner, const void* description, const std::string& name) {
  const std::vector<BoundAttribute>& attributes = boundAttributes(owner);
  for (const auto& [element, attribute] : attributes) {
    if (!isNumericKind(attribute->kind)) continue;
    const double value = attribute->binding.get_number(description);
    const bool finite = std::isfinite(value);
    if (finite && attribute->range.contains(value)) continue;
    const std::string label = "<" + element->name + ">" + (name.empty() ? "" : " '" + name + "'");
    const std::string what =
        attribute->phrase.empty() ? quantityDimension(attribute->kind).phrase : attribute->phrase;
    throw std::invalid_argument(label + ": " + attribute->name + " is " +
                                shownValue(value, attribute->kind) + "; expected " +
                                (finite ? attribute->range.text() : std::string("a finite number")) +
                                " (" + what + ")");
  }
  if (attributes.empty())
    throw std::logic_error("requireDeclaredRanges: the schema binds no attribute to this type");
}

void requireDeclaredRanges(const ModelDescription& model) {
  forEachDescription(model, [](const auto& description, const std::string& name) {
    requireDeclaredRanges(description, name);
  });
}

}  // namespace rotordrop
