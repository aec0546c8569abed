// The model writer: the inverse of the reader's conversion pass. Each element
// is written through its declaration in the schema table (ModelSchema.cpp):
// the attributes bound to description members, references and the
// attachment to a rotor position included, are written from them
// generically, as the reader converts them; the rest (alternative forms,
// derived values) by hand here. Every
// attribute must be declared, its kind gives the SI unit written, a choice
// must be one of its words, and the attributes come out in the table's
// order, so the file reads like the documentation.

#include "rotordrop/model/ModelWriter.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>
#include <typeindex>
#include <typeinfo>

#include "rotordrop/model/ModelSchema.h"
#include "rotordrop/model/Quantity.h"

namespace rotordrop {
namespace {

std::string xmlAttributeEscape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      // A literal newline or tab in an attribute would be normalised to a
      // space by an XML parser; a character reference survives.
      case '\n': escaped += "&#10;"; break;
      case '\r': escaped += "&#13;"; break;
      case '\t': escaped += "&#9;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

/// "--" ends an XML comment early.
std::string commentSafe(std::string text) {
  for (auto at = text.find("--"); at != std::string::npos; at = text.find("--", at))
    text.replace(at, 2, "- -");
  return text;
}

/// One element's attributes, checked against its declaration. The model is
/// the one the element is part of: an attachment is written by what its
/// station is in it.
class ElementWriter {
 public:
  ElementWriter(const std::string& tag, const ModelDescription& model)
      : schema_(findElementSchema(tag)), model_(model) {
    if (!schema_) throw std::logic_error("model writer: the schema has no element <" + tag + ">");
  }

  ElementWriter& number(const std::string& name, double value_si) {
    const AttributeSchema& attribute = declared(name);
    if (!isNumericKind(attribute.kind))
      throw std::logic_error("model writer: <" + schema_->name + "> attribute '" + name +
                             "' is not numeric in the schema");
    try {
      values_[name] = formatQuantity(value_si, attribute.kind);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("model writer: <" + schema_->name + "> attribute '" + name +
                                  "' is not a finite number");
    }
    return *this;
  }

  ElementWriter& text(const std::string& name, const std::string& value) {
    const AttributeSchema& attribute = declared(name);
    if (isNumericKind(attribute.kind))
      throw std::logic_error("model writer: <" + schema_->name + "> attribute '" + name +
                             "' is numeric in the schema");
    if (attribute.kind == QuantityKind::Choice &&
        std::find(attribute.choices.begin(), attribute.choices.end(), value) == attribute.choices.end())
      throw std::logic_error("model writer: '" + value + "' is not a choice of <" + schema_->name +
                             "> attribute '" + name + "'");
    values_[name] = value;
    return *this;
  }

  /// An optional attribute whose absence means something (no housing: the
  /// ground): written only when the value is not empty.
  ElementWriter& textIfGiven(const std::string& name, const std::string& value) {
    declared(name);
    if (!value.empty()) text(name, value);
    return *this;
  }

  /// station= (body=) for a lumped station or a race; rotor= and position=
  /// for a node of the flexible rotor.
  ElementWriter& attach(const std::string& attribute, const std::string& body) {
    const int index = model_.stationIndex(body);
    if (index >= 0) {
      const StationDescription& station = model_.stations[static_cast<std::size_t>(index)];
      if (!station.rotor.empty())
        return text("rotor", station.rotor).number("position", station.position_m);
      if (model_.hasFlexibleRotor())
        throw std::invalid_argument("model writer: station '" + body +
                                    "' is not a node of the flexible rotor; a model with a "
                                    "flexible rotor has no lumped stations");
    }
    return text(attribute, body);
  }

  /// Every attribute bound to a member of Description (ModelSchema.h),
  /// from that member: the writer's part of the declarations.
  template <class Description>
  ElementWriter& bound(const Description& description) {
    return bound(&description, typeid(Description));
  }

  /// The same for a description of type `type`.
  ElementWriter& bound(const void* description, std::type_index type) {
    for (const auto& attribute : schema_->attributes) {
      const AttributeBinding& binding = attribute.binding;
      if (!binding.convertedFromBinding()) continue;
      if (binding.owner != type)
        throw std::logic_error("model writer: <" + schema_->name + "> attribute '" + attribute.name +
                               "' is bound to another description");
      if (binding.reference.form == ReferenceForm::Attachment) {
        attach(attribute.name, binding.get_word(description));
      } else if (isNumericKind(attribute.kind)) {
        number(attribute.name, binding.get_number(description));
      } else {
        const std::string word = binding.get_word(description);
        // An optional word without a default (a section's name) is absent when empty.
        if (attribute.required || !attribute.default_value.empty()) text(attribute.name, word);
        else textIfGiven(attribute.name, word);
      }
    }
    return *this;
  }

  /// A list of plain numbers (NumberList), each written so that it reads
  /// back bit for bit.
  ElementWriter& numbers(const std::string& name, const std::vector<double>& list) {
    std::string joined;
    for (const double value : list) {
      try {
        joined += (joined.empty() ? "" : " ") + formatQuantity(value, QuantityKind::Dimensionless);
      } catch (const std::invalid_argument&) {
        throw std::invalid_argument("model writer: <" + schema_->name + "> attribute '" + name +
                                    "' has a number that is not finite");
      }
    }
    return text(name, joined);
  }

  /// Drops an attribute bound() wrote that this element's form does not
  /// take (a transfer-function controller's PID gains).
  ElementWriter& omit(const std::string& name) {
    declared(name);
    values_.erase(name);
    return *this;
  }

  ElementWriter& names(const std::string& name, const std::vector<std::string>& list) {
    std::string joined;
    for (const auto& item : list) joined += (joined.empty() ? "" : " ") + item;
    return text(name, joined);
  }

  void writeTo(std::ostream& out, const std::string& indent) const {
    out << indent << "<" << schema_->name;
    for (const auto& attribute : schema_->attributes) {
      const auto value = values_.find(attribute.name);
      if (value != values_.end())
        out << " " << attribute.name << "=\"" << xmlAttributeEscape(value->second) << "\"";
    }
    out << "/>\n";
  }

 private:
  const AttributeSchema& declared(const std::string& name) const {
    const AttributeSchema* attribute = schema_->attribute(name);
    if (!attribute)
      throw std::logic_error("model writer: <" + schema_->name + "> has no attribute '" + name +
                             "' in the schema");
    return *attribute;
  }

  const ElementSchema* schema_;
  const ModelDescription& model_;
  std::map<std::string, std::string> values_;
};

class ModelXmlWriter {
 public:
  ModelXmlWriter(const ModelDescription& model, std::ostream& out) : model_(model), out_(out) {}

  void write() {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out_ << "<!-- Written by rotordrop from "
         << commentSafe(model_.source_file.empty() ? "a model description" : model_.source_file)
         << ":\n     the resolved model, includes and sets applied, every attribute written\n"
            "     (defaults too) in SI units.";
    if (model_.hasFlexibleRotor())
      out_ << " The flexible rotor is written as materials,\n"
              "     sections and disks; the reader derives its mesh ("
           << (model_.rotor_meshes.empty() ? 0 : model_.rotor_meshes.front().nodes.size())
           << " nodes) again from\n"
              "     them and the positions of the elements on it.";
    out_ << " -->\n";
    ElementWriter root = writerFor("rotordrop");
    root.text("format", std::to_string(kModelFormatVersion)).text("title", model_.title);
    std::ostringstream root_line;
    root.writeTo(root_line, "");
    std::string opening = root_line.str();
    opening.replace(opening.rfind("/>"), 2, ">");
    out_ << opening;

    writeBound("gravity", model_);
    for (const auto& material : model_.materials) writeMaterial(material);
    for (const auto& rotor : model_.rotors) writeRotor(rotor);
    // The kinds the schema stores, in schema order, then those written by
    // hand; the reader takes them in any order.
    for (const ElementSchema& schema : modelSchema())
      if (schema.storage.declared()) writeStored(schema);
    for (const auto& shaft : model_.shaft_couplings) writeShaft(shaft);
    for (const auto& support : model_.race_supports) writeRaceSupport(support);
    for (const auto& bearing : model_.ball_bearings) writeBallBearing(bearing);
    for (const auto& contact : model_.ring_contacts) writeRingContact(contact);
    for (const auto& amb : model_.controlled_magnetic_bearings) writeControlledMagnetic(amb);
    for (const auto& failure : model_.failures) writeFailure(failure);
    for (const auto& drive : model_.drives) writeDrive(drive);
    writeBound("simulation", model_.simulation);
    out_ << "</rotordrop>\n";
  }

 private:
  void element(const ElementWriter& writer) { writer.writeTo(out_, "  "); }

  ElementWriter writerFor(const std::string& tag) const { return ElementWriter(tag, model_); }

  /// An element that is its declaration and nothing else: every attribute
  /// bound.
  template <class Description>
  void writeBound(const std::string& tag, const Description& description) {
    element(writerFor(tag).bound(description));
  }

  /// Every element of a kind that is its declaration, from where the schema
  /// says the model keeps it (ElementStorage), in the model's order.
  void writeStored(const ElementSchema& schema) {
    const ElementStorage& storage = schema.storage;
    for (std::size_t i = 0; i < storage.count(model_); ++i) {
      const void* description = storage.item(model_, i);
      if (storage.written_alone && !storage.written_alone(description)) continue;
      element(writerFor(schema.name).bound(description, storage.description));
    }
  }

  void writeMaterial(const MaterialDescription& material) {
    // G, whether it was given or derived from Poisson's ratio.
    element(writerFor("material").bound(material).number("shear_modulus", material.shear_modulus_Pa));
  }

  void writeRotor(const RotorDescription& rotor) {
    element(writerFor("rotor").bound(rotor));
    // File order is axial order.
    for (const auto& section : rotor.sections)
      element(writerFor("section")
                  .bound(section)
                  .text("rotor", rotor.name)
                  .text("material", section.material)
                  .number("elements", section.min_elements));
    for (const auto& disk : rotor.disks)
      // The mass form, also for a disk given by its geometry.
      element(writerFor("disk")
                  .bound(disk)
                  .text("rotor", rotor.name)
                  .number("mass", disk.mass_kg)
                  .number("polar_inertia", disk.polar_inertia_kg_m2)
                  .number("diametral_inertia", disk.diametral_inertia_kg_m2));
  }

  void writeShaft(const ShaftCouplingDescription& shaft) {
    element(writerFor("shaft").bound(shaft).names("stations", shaft.stations));
  }

  void writeControlledMagnetic(const ControlledMagneticBearingDescription& amb) {
    ElementWriter writer = writerFor("controlled_magnetic_bearing");
    writer.bound(amb);
    if (amb.sensor_station != amb.station) {
      const int sensor = model_.stationIndex(amb.sensor_station);
      if (sensor < 0)
        throw std::invalid_argument("model writer: controlled_magnetic_bearing '" + amb.name +
                                    "' names unknown sensor station '" + amb.sensor_station + "'");
      writer.number("sensor_position", model_.stations[static_cast<std::size_t>(sensor)].position_m);
    }
    // The form the law reads; the reader derives the other two from it.
    if (amb.law == AmbForceLaw::Linearised)
      writer.number("current_stiffness", amb.current_stiffness_N_A)
          .number("position_stiffness", amb.position_stiffness_N_m);
    else
      writer.number("magnet_constant", amb.magnet_constant_N_m2_A2).number("air_gap", amb.air_gap_m);
    writer.number("current_limit", amb.current_limit_A);
    if (amb.controller == AmbController::Pid)
      writer.number("proportional_gain", amb.proportional_gain_A_m);
    else
      writer.omit("integral_gain").omit("derivative_gain").numbers("numerator", amb.numerator)
          .numbers("denominator", amb.denominator);
    element(writer);
  }

  void writeRaceSupport(const RaceSupportDescription& support) {
    ElementWriter writer = writerFor("race_support");
    writer.bound(support);
    // 0 is what the reader derives when there is no ring contact to take
    // the radius from (and the drag is off); the format has no way to
    // write it, since a written drag_radius must be > 0.
    if (support.drag_radius_m != 0) writer.number("drag_radius", support.drag_radius_m);
    if (support.hasStop()) writer.number("stop_clearance", support.stop_clearance_m);
    element(writer);
  }

  void writeBallBearing(const BallBearingDescription& bearing) {
    ElementWriter writer = writerFor("ball_bearing");
    writer.bound(bearing).number("balls", bearing.ball_count);
    // 0 when there is no ring contact to take it from (and no friction).
    if (bearing.bore_diameter_m != 0) writer.number("bore_diameter", bearing.bore_diameter_m);
    element(writer);
  }

  void writeRingContact(const RingContactDescription& contact) {
    ElementWriter writer = writerFor("ring_contact");
    writer.bound(contact).number("exponent", contact.hertz_exponent);
    // Without friction a lone coefficient is unused and may exceed the
    // absent other (read as 0); written together they would have to obey
    // kinetic <= static.
    const bool both = contact.friction_law != FrictionLaw::None ||
                      contact.kinetic_friction <= contact.static_friction;
    if (both || contact.static_friction != 0) writer.number("static_friction", contact.static_friction);
    if (both || contact.kinetic_friction != 0) writer.number("kinetic_friction", contact.kinetic_friction);
    element(writer);
  }

  /// A scheduled failure by its time; a triggered one by its trigger's
  /// attributes only (the reader refuses the others with it).
  void writeFailure(const FailureEvent& failure) {
    ElementWriter writer = writerFor("failure");
    // time= or a trigger with its own attributes: the reader rejects a
    // trigger's attributes on a scheduled failure, so neither is bound.
    if (!failure.triggered()) {
      writer.number("time", failure.time_s).names("elements", failure.elements);
    } else {
      writer.names("elements", failure.elements).text("trigger", keyword(failure.trigger));
      if (failure.trigger == FailureTrigger::Displacement) {
        writer.attach("station", failure.station).textIfGiven("housing", failure.housing);
      } else {
        writer.text("channel", failure.channel);
      }
      writer.number("above", failure.threshold).number("delay", failure.delay_s);
    }
    writer.text("mode", keyword(failure.mode)).text("axis", keyword(failure.axis));
    // The parameters of its mode only: the reader rejects the others'.
    if (failure.mode == FailureMode::Sensor)
      writer.number("sensor_gain", failure.sensor_gain).number("sensor_offset", failure.sensor_offset_m);
    if (failure.mode == FailureMode::Amplifier) writer.number("current_limit", failure.current_limit_A);
    element(writer);
  }

  void writeDrive(const DriveDescription& drive) {
    ElementWriter writer = writerFor("drive");
    writer.bound(drive);
    // The reader accepts end_torque only with a ramp.
    if (drive.ramp_time_s > 0) writer.number("end_torque", drive.end_torque_N_m);
    element(writer);
  }

  const ModelDescription& model_;
  std::ostream& out_;
};

}  // namespace

void writeModelXml(const ModelDescription& model, std::ostream& out) {
  // Into a buffer first, so that a description the format cannot express
  // leaves no half-written file behind.
  std::ostringstream text;
  ModelXmlWriter(model, text).write();
  out << text.str();
}

std::string modelXml(const ModelDescription& model) {
  std::ostringstream text;
  writeModelXml(model, text);
  return text.str();
}

}  // namespace rotordrop
