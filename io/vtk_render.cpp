// SPDX-License-Identifier: AGPL-3.0-or-later
// Offscreen pictures of a .vtu mesh (io/vtk_render.h).
#include <X11/Xlib.h>
// Xlib's macros clash with names in VTK's headers.
#undef Bool
#undef Status
#undef None
#undef Success

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <unordered_set>

#include "io/atomic_write.h"
#include "io/vtk_messages.h"
#include "io/vtk_render.h"
#include "kernel/error.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;
using detail::VtkMessages;
using Rgb = std::array<double, 3>;

// A categorical palette (Tableau 10, then ten further hues), ordered so that consecutive
// cells, which are often neighbours, differ strongly.
constexpr std::array<Rgb, 20> kPalette{{
    {0.306, 0.475, 0.655}, {0.949, 0.557, 0.169}, {0.349, 0.631, 0.310}, {0.882, 0.341, 0.349},
    {0.463, 0.718, 0.698}, {0.929, 0.788, 0.282}, {0.690, 0.478, 0.631}, {1.000, 0.616, 0.655},
    {0.612, 0.459, 0.373}, {0.729, 0.690, 0.675}, {0.620, 0.792, 0.882}, {0.737, 0.741, 0.133},
    {0.580, 0.404, 0.741}, {0.090, 0.745, 0.812}, {0.839, 0.153, 0.157}, {0.682, 0.780, 0.910},
    {0.596, 0.875, 0.541}, {0.549, 0.337, 0.294}, {0.969, 0.714, 0.824}, {0.498, 0.498, 0.498},
}};

Rgb cell_colour(std::size_t rank) {
  const Rgb base = kPalette[rank % kPalette.size()];
  const double lighten = 1.0 - std::pow(0.6, static_cast<double>(rank / kPalette.size()));  // 0 first round
  return {base[0] + (1 - base[0]) * lighten * 0.7, base[1] + (1 - base[1]) * lighten * 0.7,
          base[2] + (1 - base[2]) * lighten * 0.7};
}

vtkSmartPointer<vtkUnstructuredGrid> read_grid(const fs::path& vtu) {
  std::error_code ec;
  if (!fs::is_regular_file(vtu, ec)) throw InputError(vtu.string() + ": no such file");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  VtkMessages messages(reader);
  detail::watch_reader(reader, messages);
  reader->SetFileName(vtu.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  if (!messages.text().empty() || reader->GetErrorCode() != 0 || grid == nullptr)
    throw InputError(vtu.string() + ": not a readable VTK UnstructuredGrid file: " + messages.text());
  if (grid->GetNumberOfCells() == 0) throw InputError(vtu.string() + ": the mesh has no elements");
  return grid;
}

vtkDataArray* cell_array(vtkUnstructuredGrid* grid, const fs::path& vtu, const char* name) {
  vtkDataArray* a = grid->GetCellData()->GetArray(name);
  if (a == nullptr || a->GetNumberOfComponents() != 1)
    throw InputError(vtu.string() + ": no cell array '" + name + "' (write it with vtmesh mesh)");
  return a;
}

// Gives every cell of the surface the colour colour_of(i), as RGB scalars drawn directly.
template <class ColourOf>
void paint(vtkPolyData* surface, vtkPolyDataMapper* mapper, const char* name, ColourOf colour_of) {
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName(name);
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(surface->GetNumberOfCells());
  for (vtkIdType i = 0; i < surface->GetNumberOfCells(); ++i) {
    const Rgb c = colour_of(i);
    for (int k = 0; k < 3; ++k) rgb->SetComponent(i, k, std::round(255 * c[k]));
  }
  surface->GetCellData()->SetScalars(rgb);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
}

// Colours the surface's cells by their analysis cell.
void colour_by_cell(vtkUnstructuredGrid* grid, vtkPolyData* surface, vtkPolyDataMapper* mapper,
                    const fs::path& vtu) {
  vtkDataArray* ids = cell_array(grid, vtu, "cell_id");
  std::map<long long, std::size_t> rank;
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i) rank.emplace(static_cast<long long>(ids->GetTuple1(i)), 0);
  std::size_t next = 0;
  for (auto& [id, r] : rank) r = next++;
  vtkDataArray* surface_ids = surface->GetCellData()->GetArray("cell_id");
  paint(surface, mapper, "cell_colour", [&](vtkIdType i) { return cell_colour(rank.at(static_cast<long long>(surface_ids->GetTuple1(i)))); });
}

// Colours the surface's cells by the type of the element they bound: hexes, pyramids, tets.
void colour_by_strategy(vtkUnstructuredGrid* grid, vtkPolyData* surface, vtkPolyDataMapper* mapper, const fs::path& vtu) {
  cell_array(grid, vtu, "element_type");  // refused with the file's name when it is missing
  vtkDataArray* types = surface->GetCellData()->GetArray("element_type");
  paint(surface, mapper, "strategy_colour", [&](vtkIdType i) {
    const int type = static_cast<int>(types->GetTuple1(i));
    return type == VTK_HEXAHEDRON ? Rgb{0.27, 0.51, 0.71}
           : type == VTK_PYRAMID  ? Rgb{0.99, 0.55, 0.24}
           : type == VTK_TETRA    ? Rgb{0.40, 0.74, 0.39}
                                  : Rgb{0.6, 0.6, 0.6};
  });
}

// ColorBrewer's RdYlBu: red (worst) through pale yellow to blue (1).
vtkSmartPointer<vtkLookupTable> quality_table(double lo) {
  constexpr std::array<Rgb, 5> kRdYlBu{{{0.843, 0.188, 0.153}, {0.992, 0.682, 0.380}, {1.000, 1.000, 0.749},
                                        {0.671, 0.851, 0.914}, {0.271, 0.459, 0.706}}};
  vtkNew<vtkColorTransferFunction> f;
  f->SetColorSpaceToRGB();
  for (std::size_t i = 0; i < kRdYlBu.size(); ++i)
    f->AddRGBPoint(lo + (1 - lo) * static_cast<double>(i) / 4, kRdYlBu[i][0], kRdYlBu[i][1], kRdYlBu[i][2]);
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(256);
  lut->SetRange(lo, 1.0);
  for (int i = 0; i < 256; ++i) {
    double c[3];
    f->GetColor(lo + (1 - lo) * i / 255.0, c);
    lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  lut->Build();
  return lut;
}

void style_text(vtkTextProperty* t, int size) {
  t->SetColor(0.1, 0.1, 0.1);
  t->SetFontFamilyToArial();
  t->SetFontSize(size);
  t->BoldOff();
  t->ItalicOff();
  t->ShadowOff();
}

// Colours by scaled Jacobian; returns the colour bar for it. `lo` is the bar's lower end.
vtkSmartPointer<vtkScalarBarActor> colour_by_quality(vtkUnstructuredGrid* grid, vtkPolyDataMapper* mapper,
                                                     const fs::path& vtu, int height, double& lo) {
  vtkDataArray* q = cell_array(grid, vtu, "scaled_jacobian");
  double range[2];
  q->GetRange(range);
  lo = std::min(0.9, std::floor(range[0] * 10) / 10);
  const auto lut = quality_table(lo);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("scaled_jacobian");
  mapper->SetColorModeToMapScalars();
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(lo, 1.0);
  mapper->UseLookupTableScalarRangeOff();
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lut);
  bar->SetTitle("Scaled Jacobian");
  bar->SetNumberOfLabels(6);
  bar->SetLabelFormat("%.2f");
  bar->UnconstrainedFontSizeOn();
  style_text(bar->GetTitleTextProperty(), std::max(10, height / 40));
  style_text(bar->GetLabelTextProperty(), std::max(9, height / 48));
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->SetPosition(0.2, 0.12);
  bar->SetPosition2(0.6, 0.76);
  bar->SetBarRatio(0.35);
  bar->SetVerticalTitleSeparation(std::max(4, height / 60));
  bar->SetTextPositionToSucceedScalarBar();
  return bar;
}

struct ViewAxes {
  std::array<double, 3> towards_camera, up;
};

ViewAxes view_axes(RenderView v) {
  const double s = 1 / std::sqrt(3.0);
  switch (v) {
    case RenderView::Iso: return {{s, -s, s}, {0, 0, 1}};
    case RenderView::X: return {{1, 0, 0}, {0, 0, 1}};
    case RenderView::Y: return {{0, -1, 0}, {0, 0, 1}};
    case RenderView::Z: return {{0, 0, 1}, {0, 1, 0}};
  }
  return {{0, 0, 1}, {0, 1, 0}};
}

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// A parallel projection along the view, scaled so that the bounding box fills the viewport
// (aspect width / height) with a margin.
void fit_camera(vtkCamera* camera, const double b[6], RenderView view, double aspect) {
  const ViewAxes ax = view_axes(view);
  const std::array<double, 3> c{(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
  const std::array<double, 3>& d = ax.towards_camera;
  std::array<double, 3> up = ax.up;
  const double k = dot(up, d);
  for (int i = 0; i < 3; ++i) up[i] -= k * d[i];
  const double n = std::sqrt(dot(up, up));
  for (double& x : up) x /= n;
  const std::array<double, 3> right{up[1] * d[2] - up[2] * d[1], up[2] * d[0] - up[0] * d[2],
                                    up[0] * d[1] - up[1] * d[0]};
  double half_w = 0, half_h = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const std::array<double, 3> p{b[corner & 1] - c[0], b[2 + ((corner >> 1) & 1)] - c[1], b[4 + ((corner >> 2) & 1)] - c[2]};
    half_w = std::max(half_w, std::abs(dot(p, right)));
    half_h = std::max(half_h, std::abs(dot(p, up)));
  }
  const double diagonal = std::sqrt(std::pow(b[1] - b[0], 2) + std::pow(b[3] - b[2], 2) + std::pow(b[5] - b[4], 2));
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(c[0], c[1], c[2]);
  camera->SetPosition(c[0] + 2 * diagonal * d[0], c[1] + 2 * diagonal * d[1], c[2] + 2 * diagonal * d[2]);
  camera->SetViewUp(up[0], up[1], up[2]);
  camera->SetParallelScale(std::max(half_h, half_w / aspect) * 1.1);
  camera->SetClippingRange(0.5 * diagonal, 3.5 * diagonal);
}

std::string caption(vtkUnstructuredGrid* grid, const fs::path& vtu, RenderColor color) {
  vtkIdType hexes = 0;
  for (vtkIdType i = 0; i < grid->GetNumberOfCells(); ++i) hexes += grid->GetCellType(i) == VTK_HEXAHEDRON;
  vtkDataArray* ids = grid->GetCellData()->GetArray("cell_id");
  std::unordered_set<long long> cells;
  for (vtkIdType i = 0; ids != nullptr && i < ids->GetNumberOfTuples(); ++i)
    cells.insert(static_cast<long long>(ids->GetTuple1(i)));
  const vtkIdType n = grid->GetNumberOfCells();
  std::string text = hexes == n ? fmt::format("{} hexes", n) : fmt::format("{} elements ({} hexes)", n, hexes);
  if (ids != nullptr) text += fmt::format(", {} cells", cells.size());
  if (color == RenderColor::Strategy) {
    vtkIdType pyramids = 0, tets = 0;
    for (vtkIdType i = 0; i < n; ++i) pyramids += grid->GetCellType(i) == VTK_PYRAMID, tets += grid->GetCellType(i) == VTK_TETRA;
    text += fmt::format("; hexes blue, {} pyramids orange, {} tets green", pyramids, tets);
  }
  if (color == RenderColor::Quality) {
    double r[2];
    cell_array(grid, vtu, "scaled_jacobian")->GetRange(r);
    text += fmt::format("; scaled Jacobian min {:.3f}", r[0]);
  }
  return text;
}

void add_caption(vtkRenderer* renderer, const std::string& text, int height) {
  vtkNew<vtkTextActor> actor;
  actor->SetInput(text.c_str());
  style_text(actor->GetTextProperty(), std::max(10, height / 40));
  actor->GetTextProperty()->SetColor(0.3, 0.3, 0.3);
  actor->SetDisplayPosition(std::max(6, height / 60), std::max(6, height / 60));
  renderer->AddActor2D(actor);
}

vtkSmartPointer<vtkActor> surface_actor(vtkPolyDataMapper* mapper) {
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->EdgeVisibilityOn();
  p->SetEdgeColor(0.13, 0.13, 0.13);
  p->SetLineWidth(1.0);
  p->SetAmbient(0.3);
  p->SetDiffuse(0.75);
  p->SetSpecular(0.0);
  return actor;
}

// A key light above and to the left of the camera and a weaker fill from the right, both
// moving with the camera, so that the three faces seen along a diagonal differ in shade.
void add_lights(vtkRenderer* renderer) {
  renderer->AutomaticLightCreationOff();
  const std::array<std::array<double, 4>, 2> lights{{{-0.5, 0.9, 1.0, 0.85}, {0.8, -0.2, 1.0, 0.45}}};
  for (const auto& l : lights) {
    vtkNew<vtkLight> light;
    light->SetLightTypeToCameraLight();
    light->SetPosition(l[0], l[1], l[2]);
    light->SetFocalPoint(0, 0, 0);
    light->SetIntensity(l[3]);
    renderer->AddLight(light);
  }
}

void write_png(vtkRenderWindow* window, const fs::path& png) {
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->Update();
  write_atomically(png, "render", [&](const fs::path& tmp) {
    vtkNew<vtkPNGWriter> writer;
    const VtkMessages messages(writer);
    writer->SetFileName(tmp.c_str());
    writer->SetCompressionLevel(9);  // pictures for a README: small files
    writer->SetInputConnection(capture->GetOutputPort());
    writer->Write();
    if (writer->GetErrorCode() != 0 || !messages.text().empty() || !fs::exists(tmp))
      throw IoError("render: cannot write " + png.string() + ": " + messages.text());
  });
}

}  // namespace

bool display_available() {
  const char* name = std::getenv("DISPLAY");
  if (name == nullptr || *name == '\0') return false;
  Display* display = XOpenDisplay(name);
  if (display == nullptr) return false;
  XCloseDisplay(display);
  return true;
}

void render_vtu(const fs::path& vtu, const fs::path& png, const RenderOptions& o) {
  VTM_REQUIRE(o.width >= 16 && o.width <= 8192 && o.height >= 16 && o.height <= 8192,
              fmt::format("render_vtu: picture size {}x{} outside 16..8192", o.width, o.height));
  const vtkSmartPointer<vtkUnstructuredGrid> grid = read_grid(vtu);
  if (!display_available())
    throw IoError("vtmesh render needs an X display (Debian's VTK draws through X11); run it under xvfb-run -a");
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(grid);
  surface->Update();
  vtkPolyData* poly = surface->GetOutput();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOn();
  double lo = 0;
  vtkSmartPointer<vtkScalarBarActor> bar;
  if (o.color == RenderColor::Cell) colour_by_cell(grid, poly, mapper, vtu);
  else if (o.color == RenderColor::Strategy) colour_by_strategy(grid, poly, mapper, vtu);
  else bar = colour_by_quality(grid, mapper, vtu, o.height, lo);

  const double split = bar ? 0.78 : 1.0;  // the colour bar takes the right part
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(8);
  window->SetSize(o.width, o.height);
  vtkNew<vtkRenderer> scene;
  scene->SetViewport(0, 0, split, 1);
  scene->SetBackground(1, 1, 1);
  scene->AddActor(surface_actor(mapper));
  add_lights(scene);
  add_caption(scene, caption(grid, vtu, o.color), o.height);
  window->AddRenderer(scene);
  vtkNew<vtkRenderer> legend;
  if (bar) {
    legend->SetViewport(split, 0, 1, 1);
    legend->SetBackground(1, 1, 1);
    legend->AddActor2D(bar);
    window->AddRenderer(legend);
  }
  double bounds[6];
  grid->GetBounds(bounds);
  fit_camera(scene->GetActiveCamera(), bounds, o.view, split * o.width / o.height);
  window->Render();
  write_png(window, png);
}

PictureInfo read_picture_info(const fs::path& png) {
  std::error_code ec;
  if (!fs::is_regular_file(png, ec)) throw InputError(png.string() + ": no such file");
  vtkNew<vtkPNGReader> reader;
  VtkMessages messages(reader);
  messages.watch(reader->GetExecutive());
  if (reader->CanReadFile(png.c_str()) == 0) throw InputError(png.string() + ": not a PNG file");
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* pixels = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!messages.text().empty() || pixels == nullptr || pixels->GetNumberOfComponents() < 3)
    throw InputError(png.string() + ": not a readable RGB PNG: " + messages.text());
  int dims[3];
  image->GetDimensions(dims);
  std::unordered_set<std::uint32_t> colours;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i) {
    double c[4];
    pixels->GetTuple(i, c);
    colours.insert(static_cast<std::uint32_t>(c[0]) << 16 | static_cast<std::uint32_t>(c[1]) << 8 |
                   static_cast<std::uint32_t>(c[2]));
  }
  return {dims[0], dims[1], colours.size()};
}

}  // namespace vtm::io
