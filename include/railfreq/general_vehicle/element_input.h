#pragma once
/// A suspension element of the general deck (general_vehicle/vehicle_deck.h) after placement
/// and mirroring: what every kind shares (card, name, the two bodies, the point), and the
/// kind's own parameters behind ElementParameters (one file per kind,
/// general_vehicle/elements/<kind>.h, registered in src/general_vehicle/elements/).
/// Positions in the vehicle frame (m), values in SI.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/deck/source_location.h"
#include "railfreq/model/attachment.h"
#include "railfreq/model/dof.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::general_vehicle {

struct VehicleElementInput;

/// The body name of the ground in A= and B=.
inline constexpr const char* kGroundBody = "GROUND";

/// What an element kind's builder uses: the vehicle being built, attachments by body name,
/// and the notes on what the linear analyses see of a nonlinear element.
class ElementBuildContext {
 public:
  ElementBuildContext(model::Vehicle* vehicle, const std::map<std::string, int>* body_index,
                      std::vector<std::string>* notes)
      : vehicle_(vehicle), body_index_(body_index), notes_(notes) {}
  model::Vehicle& vehicle() const { return *vehicle_; }
  /// The attachment of `body` (full name, or GROUND) at vehicle-frame point p_m (m).
  model::Attachment At(const std::string& body, const Eigen::Vector3d& p_m) const;
  /// The body's index in the vehicle, −1 for GROUND.
  int BodyOrGround(const std::string& body) const;
  /// Adds a linearisation note (GeneralVehicle::linearisation_notes).
  void Note(std::string note) const { notes_->push_back(std::move(note)); }

 private:
  model::Vehicle* vehicle_;
  const std::map<std::string, int>* body_index_;
  std::vector<std::string>* notes_;
};

/// The parameters of one element kind, as read.
class ElementParameters {
 public:
  virtual ~ElementParameters() = default;
  /// The image under the reflection y → −y (MIRROR=Y); the point is mirrored by the reader.
  virtual std::shared_ptr<const ElementParameters> Mirrored() const = 0;
  /// Adds the model element(s) of `element` to the vehicle.
  /// @throws std::invalid_argument if the model rejects the element.
  virtual void Build(const VehicleElementInput& element, const ElementBuildContext& context) const = 0;
  /// The "Values" column of the report's suspension table (SI).
  virtual std::string Describe() const = 0;
};

/// The line of DAMPER and FRICTION: AXIS=x|y|z (both ends at the point), or the line from
/// the point to the B point XB= YB= ZB=.
struct ElementLine {
  model::Axis axis = model::Axis::kZ;                    ///< AXIS= (along_axis)
  bool along_axis = true;
  Eigen::Vector3d point_b_m = Eigen::Vector3d::Zero();   ///< B end (the point for AXIS=)
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< n, unit, A → B
  ElementLine Mirrored() const {
    ElementLine m = *this;
    m.point_b_m.y() = -point_b_m.y();
    m.direction.y() = -direction.y();
    return m;
  }
};

/// A suspension element, after placement and mirroring.
struct VehicleElementInput {
  std::string card;               ///< card name as written
  std::string name;
  deck::SourceLocation where;
  std::string body_a, body_b;     ///< full body names, "GROUND" for the ground
  deck::SourceLocation body_a_where, body_b_where;
  bool has_point = true;          ///< false: no point (ANTIROLL)
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();   ///< element point (A end of a line)
  std::shared_ptr<const ElementParameters> parameters;

  /// The kind's parameters if they are a T (general_vehicle/elements/<kind>.h), else null.
  template <class T>
  const T* As() const {
    return dynamic_cast<const T*>(parameters.get());
  }
};

}  // namespace railfreq::general_vehicle
