#pragma once
// The ranges the schema declares (ModelSchema.cpp) and the checks between
// attributes (DescriptionChecks.h) applied to descriptions that were built
// in code instead of read from a file, so that a Simbody element or a
// direct-engine model made by hand gets the same checks as the reader's:
// one place says what a valid stiffness is, one what a consistent contact.

#include <string>
#include <typeindex>
#include <typeinfo>

namespace rotordrop {

struct ModelDescription;

/// Checks every numeric attribute the schema binds to a member of the
/// description of type `owner`: the member's value must be a finite number
/// in the attribute's declared range. Throws std::invalid_argument naming the
/// element, the attribute, the value with its SI unit and the range:
/// "<magnetic_bearing> 'amb1': stiffness is -5 N/m; expected >= 0 (a stiffness)".
/// Then the description's own checks (checkDescription, DescriptionChecks.h),
/// worded the same way: "<ring_contact> 'c': kinetic_friction is 0.5,
/// greater than static_friction 0.3; expected kinetic friction <= static
/// friction". `name` is the element's name for the message (empty for
/// singletons).
void requireDeclaredRanges(std::type_index owner, const void* description, const std::string& name);

/// The same for a description whose type is known at compile time.
template <class Description>
void requireDeclaredRanges(const Description& description, const std::string& name) {
  requireDeclaredRanges(std::type_index(typeid(Description)), &description, name);
}

/// Every element of a model, the simulation settings and gravity.
void requireDeclaredRanges(const ModelDescription& model);

}  // namespace rotordrop
