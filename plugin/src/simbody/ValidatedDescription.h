#pragma once
// An element's parameter object checked on its way into the element.

#include "rotordrop/model/DeclaredRanges.h"

namespace rotordrop::detail {

/// The description itself, once every attribute the schema binds to it is
/// in its declared range (requireDeclaredRanges; std::invalid_argument
/// naming element, attribute, value and range otherwise). Called while the
/// element's implementation is made, before it is handed to the force
/// subsystem, so that a refused description adds nothing to the system.
template <class Description>
const Description& validated(const Description& description) {
  requireDeclaredRanges(description, description.name);
  return description;
}

}  // namespace rotordrop::detail
