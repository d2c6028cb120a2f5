// SPDX-License-Identifier: AGPL-3.0-or-later
// hexmesh::Mesh <-> vtkUnstructuredGrid, and the .vtu writer and reader (io/vtu.h).
// Every VTK message goes to an observer, never to the console: library code never prints.
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeUInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVariant.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <set>
#include <string>

#include "io/atomic_write.h"
#include "io/id_index.h"
#include "io/vtk_messages.h"
#include "io/vtu.h"
#include "kernel/error.h"

namespace vtm::io {

namespace detail {

VtkMessages::VtkMessages(vtkObject* object) : callback_(vtkCallbackCommand::New()) {
  callback_->SetClientData(&text_);
  callback_->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* text = static_cast<std::string*>(client);
    if (call == nullptr || text->size() > 2000) return;
    std::string m = static_cast<const char*>(call);
    while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
    *text += (text->empty() ? "" : "; ") + m;
  });
  watch(object);
}

void VtkMessages::watch(vtkObject* other) {
  other->AddObserver(vtkCommand::ErrorEvent, callback_);
  other->AddObserver(vtkCommand::WarningEvent, callback_);
  objects_.push_back(other);
}

vtkCommand* VtkMessages::command() const { return callback_; }

VtkMessages::~VtkMessages() {
  for (vtkObject* o : objects_) o->RemoveObserver(callback_);
  callback_->Delete();
}

std::string VtkMessages::text() const { return text_; }

void watch_reader(vtkXMLReader* reader, VtkMessages& messages) {
  reader->SetReaderErrorObserver(messages.command());
  reader->SetParserErrorObserver(messages.command());
  messages.watch(reader->GetExecutive());
}

}  // namespace detail

namespace {

using detail::VtkMessages;
using detail::watch_reader;

using hexmesh::Element;
using hexmesh::ElementType;
using hexmesh::Mesh;

// VTK's wedge is Nastran's with each triangle reversed; the permutation is its own inverse.
constexpr std::array<int, 8> kSameOrder{0, 1, 2, 3, 4, 5, 6, 7};
constexpr std::array<int, 8> kWedgeOrder{0, 2, 1, 3, 5, 4, 6, 7};

const std::array<int, 8>& vtk_order(ElementType t) { return t == ElementType::Wedge6 ? kWedgeOrder : kSameOrder; }

unsigned char vtk_type(ElementType t) {
  switch (t) {
    case ElementType::Hex8: return VTK_HEXAHEDRON;
    case ElementType::Wedge6: return VTK_WEDGE;
    case ElementType::Pyramid5: return VTK_PYRAMID;
    case ElementType::Tet4: return VTK_TETRA;
    case ElementType::Quad4: return VTK_QUAD;
    case ElementType::Tri3: return VTK_TRIANGLE;
  }
  return VTK_EMPTY_CELL;
}

std::optional<ElementType> element_type(int vtk) {
  for (ElementType t : {ElementType::Hex8, ElementType::Wedge6, ElementType::Pyramid5, ElementType::Tet4,
                        ElementType::Quad4, ElementType::Tri3})
    if (vtk_type(t) == vtk) return t;
  return std::nullopt;
}

template <class Array, class Value>
void add_array(vtkFieldData* data, const std::string& name, const std::vector<Value>& values) {
  vtkNew<Array> a;
  a->SetName(name.c_str());
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
  data->AddArray(a);
}

void set_cells(vtkUnstructuredGrid* grid, const Mesh& mesh) {
  const detail::IdIndex index = detail::index_of(mesh.nodes);
  std::size_t total = 0;
  for (const Element& e : mesh.elements) total += static_cast<std::size_t>(hexmesh::node_count(e.type));
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  vtkNew<vtkUnsignedCharArray> types;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(mesh.elements.size() + 1));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(total));
  types->SetNumberOfValues(static_cast<vtkIdType>(mesh.elements.size()));
  vtkIdType at = 0, cell = 0;
  offsets->SetValue(0, 0);
  for (const Element& e : mesh.elements) {
    const auto& order = vtk_order(e.type);
    for (int i = 0; i < hexmesh::node_count(e.type); ++i)
      connectivity->SetValue(at++, static_cast<vtkIdType>(*index.find(e.nodes[order[i]])));
    types->SetValue(cell, vtk_type(e.type));
    offsets->SetValue(++cell, at);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(types, cells);
}

vtkSmartPointer<vtkUnstructuredGrid> to_grid(const Mesh& mesh, const VtuDoubleArrays& doubles,
                                             const VtuIntArrays& ints) {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.nodes.size()));
  std::vector<std::uint32_t> node_ids, element_ids, pids;
  std::vector<unsigned char> types;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const auto& p = mesh.nodes[i].point;
    points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
    node_ids.push_back(mesh.nodes[i].id);
  }
  grid->SetPoints(points);
  set_cells(grid, mesh);
  for (const Element& e : mesh.elements) {
    element_ids.push_back(e.id);
    pids.push_back(e.property);
    types.push_back(vtk_type(e.type));
  }
  add_array<vtkTypeUInt32Array>(grid->GetPointData(), "node_id", node_ids);
  vtkCellData* cd = grid->GetCellData();
  add_array<vtkTypeUInt32Array>(cd, "element_id", element_ids);
  add_array<vtkTypeUInt32Array>(cd, "pid", pids);
  add_array<vtkUnsignedCharArray>(cd, "element_type", types);
  for (const auto& [name, values] : ints) add_array<vtkTypeInt64Array>(cd, name, values);
  for (const auto& [name, values] : doubles) add_array<vtkDoubleArray>(cd, name, values);
  return grid;
}

void set_encoding(vtkXMLUnstructuredGridWriter* w, VtuEncoding encoding) {
  w->SetHeaderTypeToUInt64();
  w->SetIdTypeToInt64();
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  switch (encoding) {
    case VtuEncoding::RawAppended: w->SetCompressorTypeToNone(); break;
    case VtuEncoding::RawAppendedZlib: w->SetCompressorTypeToZLib(); break;
    case VtuEncoding::RawAppendedLz4: w->SetCompressorTypeToLZ4(); break;
    case VtuEncoding::Base64Zlib:
      w->SetDataModeToBinary();
      w->SetCompressorTypeToZLib();
      break;
    case VtuEncoding::Base64:
      w->SetDataModeToBinary();
      w->SetCompressorTypeToNone();
      break;
  }
  // Level 1, zlib's fastest: a third of the raw size, and faster to write than uncompressed
  // base64 (less to encode); set after the compressor, which it configures.
  w->SetCompressionLevel(1);
}

void require_input(const Mesh& mesh, const VtuDoubleArrays& doubles, const VtuIntArrays& ints) {
  for (std::size_t i = 1; i < mesh.nodes.size(); ++i)
    VTM_REQUIRE(mesh.nodes[i - 1].id < mesh.nodes[i].id,
                "write_vtu: node " + std::to_string(mesh.nodes[i].id) + " out of ascending order");
  const detail::IdIndex index = detail::index_of(mesh.nodes);
  for (const Element& e : mesh.elements)
    for (int i = 0; i < hexmesh::node_count(e.type); ++i)
      VTM_REQUIRE(index.contains(e.nodes[i]), "write_vtu: element " + std::to_string(e.id) + " uses node " +
                                                  std::to_string(e.nodes[i]) + ", which the mesh lacks");
  std::set<std::string> names{"node_id", "element_id", "pid", "element_type"};
  const auto check = [&](const std::string& name, std::size_t size) {
    VTM_REQUIRE(!name.empty(), "write_vtu: an array has no name");
    VTM_REQUIRE(names.insert(name).second, "write_vtu: array name '" + name + "' used twice");
    VTM_REQUIRE(size == mesh.elements.size(), "write_vtu: array '" + name + "' has " + std::to_string(size) +
                                                  " values for " + std::to_string(mesh.elements.size()) + " elements");
  };
  for (const auto& [name, values] : doubles) check(name, values.size());
  for (const auto& [name, values] : ints) check(name, values.size());
}

// ---- reading ----

std::uint32_t id_at(vtkDataArray* ids, vtkIdType i) {
  return ids ? static_cast<std::uint32_t>(ids->GetTuple1(i)) : static_cast<std::uint32_t>(i + 1);
}

void read_nodes(vtkUnstructuredGrid* grid, Mesh& mesh) {
  vtkDataArray* ids = grid->GetPointData()->GetArray("node_id");
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    double p[3];
    grid->GetPoint(i, p);
    mesh.nodes.push_back({id_at(ids, i), {p[0], p[1], p[2]}});
  }
}

void read_elements(const std::filesystem::path& file, vtkUnstructuredGrid* grid, Mesh& mesh) {
  vtkDataArray* ids = grid->GetCellData()->GetArray("element_id");
  vtkDataArray* pids = grid->GetCellData()->GetArray("pid");
  vtkCellArray* cells = grid->GetCells();
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    const int vtk = grid->GetCellType(c);
    const auto type = element_type(vtk);
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    cells->GetCellAtId(c, n, pts);
    if (!type || n != hexmesh::node_count(*type))
      throw InputError(file.string() + ": cell " + std::to_string(c) + " has VTK type " + std::to_string(vtk) +
                       " with " + std::to_string(n) + " points, which vtmesh does not read");
    Element e;
    e.id = id_at(ids, c);
    e.type = *type;
    e.property = pids ? static_cast<std::uint32_t>(pids->GetTuple1(c)) : 0;
    const auto& order = vtk_order(e.type);
    for (int i = 0; i < n; ++i) e.nodes[order[i]] = mesh.nodes.at(static_cast<std::size_t>(pts[i])).id;
    mesh.elements.push_back(e);
  }
}

void read_cell_arrays(vtkUnstructuredGrid* grid, VtuContents& out) {
  vtkCellData* cd = grid->GetCellData();
  for (int a = 0; a < cd->GetNumberOfArrays(); ++a) {
    vtkDataArray* arr = cd->GetArray(a);
    if (arr == nullptr || arr->GetName() == nullptr || arr->GetNumberOfComponents() != 1) continue;
    const std::string name = arr->GetName();
    if (name == "element_id" || name == "pid" || name == "element_type") continue;
    const vtkIdType n = arr->GetNumberOfTuples();
    if (arr->GetDataType() == VTK_FLOAT || arr->GetDataType() == VTK_DOUBLE) {
      std::vector<double> v(static_cast<std::size_t>(n));
      for (vtkIdType i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = arr->GetTuple1(i);
      out.double_arrays.emplace_back(name, std::move(v));
    } else {
      std::vector<std::int64_t> v(static_cast<std::size_t>(n));
      for (vtkIdType i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = arr->GetVariantValue(i).ToTypeInt64();
      out.int_arrays.emplace_back(name, std::move(v));
    }
  }
}

}  // namespace

void write_vtu(const std::filesystem::path& file, const Mesh& mesh, const VtuDoubleArrays& doubles,
               const VtuIntArrays& ints, const VtuOptions& options) {
  require_input(mesh, doubles, ints);
  const vtkSmartPointer<vtkUnstructuredGrid> grid = to_grid(mesh, doubles, ints);
  write_atomically(file, "write_vtu", [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    const VtkMessages messages(writer);
    set_encoding(writer, options.encoding);
    writer->SetInputData(grid);
    writer->SetFileName(tmp.c_str());
    if (writer->Write() != 1 || writer->GetErrorCode() != 0 || !std::filesystem::exists(tmp))
      throw IoError("write_vtu: cannot write " + file.string() + ": " + messages.text());
  });
}

VtuContents read_vtu(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file.string() + ": no such file");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  VtkMessages messages(reader);
  watch_reader(reader, messages);
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!messages.text().empty() || reader->GetErrorCode() != 0 || grid == nullptr)
    throw InputError(file.string() + ": not a readable VTK UnstructuredGrid file: " + messages.text());
  VtuContents out;
  read_nodes(grid, out.mesh);
  read_elements(file, grid, out.mesh);
  read_cell_arrays(grid, out);
  return out;
}

}  // namespace vtm::io
