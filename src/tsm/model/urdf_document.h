#pragma once
// What a URDF says beyond what urdfdom reads, and the text urdfdom is given.
// urdfdom refuses a revolute joint without <limit> (valid in Drake's and
// others' files) and ignores <transmission>; this pass reads the document
// once with tinyxml2, fills in a neutral <limit> where one is missing (the
// joint is then unlimited), collects the reflected rotor inertia the file
// declares, and refuses an unexpanded xacro file with a message that says so.
#include <map>
#include <string>
#include <vector>

namespace tsm {

/// A joint's reflected rotor inertia r²·J as the file declares it.
struct DeclaredRotorInertia {
  double value = 0.0;  ///< [kg·m²]
  std::string where;  ///< e.g. "<transmission name='t1'>: drake:gear_ratio² · drake:rotor_inertia"
};

struct UrdfDocument {
  /// The text urdfdom parses: the input with a <limit> added to every
  /// revolute joint that has none.
  std::string text;
  /// Revolute joints without <limit>, in document order (taken as unlimited).
  std::vector<std::string> unlimited_joints;
  /// Per joint name, the rotor inertia of a <transmission> with Drake's
  /// drake:rotor_inertia / drake:gear_ratio, or of <dynamics armature="…">.
  std::map<std::string, DeclaredRotorInertia> rotor_inertia;
};

/// Reads `xml` (`source` names it in messages). Throws InvalidArgument
/// (field "file") for text that is not XML (with the line), a xacro file,
/// and a malformed rotor-inertia declaration (naming the element).
UrdfDocument ReadUrdfDocument(const std::string& xml, const std::string& source);

}  // namespace tsm
