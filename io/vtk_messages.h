// SPDX-License-Identifier: AGPL-3.0-or-later
/// Internal to io/: the messages VTK would print for one object (its ErrorEvent and
/// WarningEvent), collected instead, so that library code never prints. Only the io
/// translation units that use VTK include this header; it names VTK types but includes none
/// of VTK's headers.
#pragma once

#include <string>
#include <vector>

class vtkObject;
class vtkCallbackCommand;
class vtkCommand;
class vtkXMLReader;

namespace vtm::io::detail {

class VtkMessages {
 public:
  /// Pre: `object` outlives this collector (which removes its observer when destroyed).
  explicit VtkMessages(vtkObject* object);
  ~VtkMessages();
  VtkMessages(const VtkMessages&) = delete;
  VtkMessages& operator=(const VtkMessages&) = delete;
  /// Also collects what `other` reports (Pre: it outlives this collector).
  void watch(vtkObject* other);
  /// The collecting command, for VTK's own error-observer hooks (e.g. the XML parser's).
  vtkCommand* command() const;
  /// The messages so far, "; "-separated, without trailing newlines ("" if none).
  std::string text() const;

 private:
  std::string text_;
  std::vector<vtkObject*> objects_;
  vtkCallbackCommand* callback_;
};

/// Collects the messages of an XML reader, its XML parser and its pipeline executive.
void watch_reader(vtkXMLReader* reader, VtkMessages& messages);

}  // namespace vtm::io::detail
