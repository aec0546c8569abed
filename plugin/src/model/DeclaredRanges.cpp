#include "rotordrop/model/DeclaredRanges.h"

#include <cmath>
#include <stdexcept>

#include "DescriptionLists.h"
#include "rotordrop/model/DescriptionChecks.h"
#include "rotordrop/model/ModelDescription.h"
#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/Quantity.h"

namespace rotordrop {

void requireDeclaredRanges(std::type_index owner, const void* description, const std::string& name) {
  const std::vector<BoundAttribute>& attributes = boundAttributes(owner);
  if (attributes.empty())
    throw std::logic_error("requireDeclaredRanges: the schema binds no attribute to this type");
  const ElementSchema& element = *attributes.front().element;
  const std::string label = "<" + element.name + ">" + (name.empty() ? "" : " '" + name + "'");
  for (const BoundAttribute& bound : attributes) {
    const AttributeSchema* attribute = bound.attribute;
    if (!isNumericKind(attribute->kind)) continue;
    const double value = attribute->binding.get_number(description);
    const bool finite = std::isfinite(value);
    if (finite && attribute->range.contains(value)) continue;
    const std::string what =
        attribute->phrase.empty() ? quantityDimension(attribute->kind).phrase : attribute->phrase;
    throw std::invalid_argument(label + ": " + attribute->name + " is " +
                                quotedSi(value, attribute->kind) + "; expected " +
                                (finite ? attribute->range.text() : std::string("a finite number")) +
                                " (" + what + ")");
  }
  // The cross-checks assume the ranges above (a whole ball count, a
  // positive diameter), so they come second, as in the reader.
  if (const auto problem = checkDescription(owner, description, SiValues(element.name)))
    throw std::invalid_argument(label + ": " + problem->attribute + " " + problem->message);
}

void requireDeclaredRanges(const ModelDescription& model) {
  forEachStoredKind([&](const ElementStorage& storage) {
    for (std::size_t i = 0; i < storage.count(model); ++i) {
      const void* description = storage.item(model, i);
      requireDeclaredRanges(storage.description, description, storage.name(description));
    }
  });
  forEachUnstoredDescription(model, [](const auto& description, const std::string& name) {
    requireDeclaredRanges(description, name);
  });
  if (const auto problem = checkBeamMoments(model))
    throw std::invalid_argument("<simulation>: " + problem->attribute + " " + problem->message);
}

}  // namespace rotordrop
