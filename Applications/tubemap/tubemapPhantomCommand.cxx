// SPDX-License-Identifier: BSD-3-Clause
// `tubemap phantom`: writes the synthetic colon phantom (DICOM CT, centerline, surface, polyps).
#include "tubemapCommands.h"

#include "tubemapArrayNames.h"
#include "tubemapColonPhantom.h"
#include "vtkTubeMapColonPhantomSource.h"
#include "vtkTubeMapDICOMSeriesWriter.h"
#include "vtkTubeMapPhantomOutputs.h"

#include <vtkDoubleArray.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <iomanip>
#include <sstream>
#include <filesystem>

namespace tubemap
{
namespace cli
{
namespace
{
const char* const kPhantomHelp = R"(tubemap phantom --out DIR [options]

Builds the synthetic large intestine (rectum, sigmoid loop, descending colon, splenic flexure,
transverse colon, hepatic flexure, ascending colon, cecum; 1.2-1.6 m; radius 12-35 mm; haustral
folds; sessile polyps) in patient LPS coordinates and writes to DIR:
  dicom/            CT series (HU, RescaleIntercept -1024), one file per slice
  centerline.vtp    the true centerline, about 1 mm spacing, point array Radius (mm)
  surface.vtp       the lumen surface: closed, manifold, genus 0
  polyps.csv        id,diameter_mm,x,y,z (polyp centres, patient LPS mm)
  collapsed.csv     with --collapse N: id,start_arc_mm,end_arc_mm,start_x,start_y,start_z,
                    end_x,end_y,end_z (where the lumen is closed, arc along centerline.vtp)
  fluid.csv         with --fluid N: id,start_arc_mm,end_arc_mm,fill,start_x,...,end_z (fill:
                    the fraction of the lumen's diameter under fluid in the pool's middle)

Options:
  --out DIR             output folder (created; required)
  --seed N              random seed (default 1); the same seed gives the same files
  --polyps LIST         polyp diameters in mm, comma separated, or "none" (default 4,6,10)
  --collapse N          close the lumen in N segments (default 0; at most 5: one per 200 mm of
                        the shortest, 1200 mm colon less 100 mm at either end), each 20-50 mm,
                        seeded, away from the ends and the polyps: soft tissue there in the CT, so
                        its air splits into N + 1 pieces. surface.vtp stays the whole, uncollapsed
                        lumen and centerline.vtp the whole centerline (through the collapses),
                        with the point array Collapsed (1 in a collapse, else 0)
  --fluid N             N pools of tagged fluid (default 0; at most 3), 30-60 mm each, seeded,
                        lying posterior (the scan is supine; HFS or FFS only); the first fills
                        the lumen completely, so it splits the air too; centerline.vtp gets the
                        point array FluidFill (filled fraction of the diameter)
  --fluid-hu HU         the tagged fluid's density (default 500; 200 to 1500)
  --position POS        PatientPosition: HFS, HFP, FFS, FFP, HFDL, HFDR (default HFS)
  --oblique DEG         tilt the slices about the row direction (default 0)
  --spacing MM          isotropic voxel spacing of the CT (default 0.8)
  --noise HU            Gaussian noise standard deviation (default 20)
  --rings MM            distance between surface vertex rings (default 2)
  --ring-vertices N     vertices per ring (default 48)
  --no-dicom            skip the volume and the DICOM series
  --prone-pair          two scans of one colon: DIR/supine/ (HFS) and DIR/prone/ (HFP), the
                        prone colon deformed (transverse and sigmoid moved by up to 50 mm,
                        stretch up to 14 %, radius change up to 20 %, twist up to 60 degrees;
                        polyps carried with the wall, same ids); supine/surface.vtp gets the
                        point array ProneCorrespondence, each vertex's true prone position
  --quiet               no progress output
  --threads N           worker threads
)";

void WritePolyData(vtkPolyData* data, const std::string& path)
{
  const std::string tmp = TemporaryName(path);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(data);
  w->SetFileName(tmp.c_str());
  // Appended raw LZ4, as map.vtp: `tubemap map` reads these, and decoding base64 zlib was a
  // large part of its read time for the 1.6M-face surface.
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToLZ4();
  if (w->Write() != 1 || w->GetErrorCode() != 0)
  {
    std::remove(tmp.c_str());
    throw InputError("cannot write '" + path + "'");
  }
  CommitFile(tmp, path);
}

// A CSV of the centerline's site table (vtkTubeMapPhantomOutputs.cxx): the row number, then the
// tuple; nothing when the centerline has no such table.
void WriteSiteTable(
  vtkPolyData* centerline, const char* name, const char* header, const std::string& path)
{
  vtkDataArray* sites = centerline->GetFieldData()->GetArray(name);
  if (!sites)
  {
    return;
  }
  std::ostringstream rows;
  rows << header << "\n" << std::setprecision(10);
  for (vtkIdType i = 0; i < sites->GetNumberOfTuples(); ++i)
  {
    rows << i;
    for (int c = 0; c < sites->GetNumberOfComponents(); ++c)
    {
      rows << "," << sites->GetComponent(i, c);
    }
    rows << "\n";
  }
  WriteFileAtomically(path, rows.str());
}

// One phantom folder: surface.vtp, centerline.vtp, polyps.csv and (with a volume) dicom/.
void WritePhantomFolder(const std::string& out, vtkPolyData* surface, vtkPolyData* centerline,
  vtkPolyData* polypData, vtkImageData* volume, const std::string& position, unsigned int uidSeed,
  Progress& progress)
{
  WritePolyData(surface, out + "/surface.vtp");
  WritePolyData(centerline, out + "/centerline.vtp");

  // polyps.csv from the polyp output (points with PolypId and PolypDiameter).
  std::ostringstream csv;
  csv << "id,diameter_mm,x,y,z\n" << std::setprecision(10);
  vtkDataArray* ids = polypData->GetPointData()->GetArray(ArrayNames::PolypId);
  vtkDataArray* diam = polypData->GetPointData()->GetArray(ArrayNames::PolypDiameter);
  for (vtkIdType i = 0; i < polypData->GetNumberOfPoints(); ++i)
  {
    double p[3];
    polypData->GetPoint(i, p);
    csv << static_cast<int>(ids->GetComponent(i, 0)) << "," << diam->GetComponent(i, 0) << ","
        << p[0] << "," << p[1] << "," << p[2] << "\n";
  }
  WriteFileAtomically(out + "/polyps.csv", csv.str());

  // collapsed.csv and fluid.csv from the centerline's field data, only when there are sites.
  WriteSiteTable(centerline, ArrayNames::CollapsedSegments,
    "id,start_arc_mm,end_arc_mm,start_x,start_y,start_z,end_x,end_y,end_z", out + "/collapsed.csv");
  WriteSiteTable(centerline, ArrayNames::FluidPools,
    "id,start_arc_mm,end_arc_mm,fill,start_x,start_y,start_z,end_x,end_y,end_z",
    out + "/fluid.csv");

  if (volume)
  {
    // Written into a temporary folder, renamed when every slice is there.
    const std::string final = out + "/dicom";
    const std::string tmp = out + "/.part-dicom";
    std::filesystem::remove_all(tmp);
    vtkNew<vtkTubeMapDICOMSeriesWriter> writer;
    writer->SetInputData(volume);
    writer->SetDirectoryName(tmp.c_str());
    writer->SetPatientPosition(position.c_str());
    writer->SetUIDSeed(uidSeed);
    progress.Watch(writer, "dicom");
    ClearVTKError();
    if (writer->Write() != 1 || writer->GetErrorCode() != 0 || !LastVTKError().empty())
    {
      std::filesystem::remove_all(tmp);
      throw InputError("dicom: " + LastVTKError());
    }
    progress.Finish("dicom");
    std::filesystem::remove_all(final);
    std::filesystem::rename(tmp, final);
  }
}

// The prone scan of the phantom and the supine surface's correspondence array (issue 22): the
// core's prone phantom (tubemapPhantomDeformation.h) through the source's output code, so
// both folders have the same layout, arrays and grid rules.
void WriteProneScan(const std::string& out, unsigned int seed, const std::vector<double>& polyps,
  const vtkbridge::PhantomOutputOptions& options, vtkPolyData* supineSurface, Progress& progress)
{
  PhantomParameters p;
  p.Seed = seed;
  p.PolypDiameters = polyps;
  const ColonPhantom supine(p);
  const ColonPhantom prone = supine.Prone();
  const PhantomSurface surface =
    supine.SurfaceWithAttributes(options.RingSpacing, options.VerticesPerRing);
  const Polyline3 mapped = prone.CorrespondingSurfacePoints(surface);
  if (static_cast<vtkIdType>(mapped.size()) != supineSurface->GetNumberOfPoints())
  {
    throw std::runtime_error("phantom: the prone correspondence does not match the supine surface");
  }
  vtkNew<vtkDoubleArray> correspondence;
  correspondence->SetName(ArrayNames::ProneCorrespondence);
  correspondence->SetNumberOfComponents(3);
  correspondence->SetNumberOfTuples(static_cast<vtkIdType>(mapped.size()));
  for (std::size_t i = 0; i < mapped.size(); ++i)
  {
    correspondence->SetTuple(static_cast<vtkIdType>(i), mapped[i].data());
  }
  supineSurface->GetPointData()->AddArray(correspondence);

  vtkNew<vtkPolyData> surfaceOut, centerlineOut, polypsOut;
  vtkNew<vtkImageData> volumeOut;
  vtkbridge::FillPhantomOutputs(prone.CenterlineModel(), prone.Wall(), p, options, surfaceOut,
    centerlineOut, polypsOut, volumeOut);
  progress.Finish("prone phantom");
  // Another UID seed: the prone series is a second series (PatientID follows the seed).
  WritePhantomFolder(out, surfaceOut, centerlineOut, polypsOut,
    options.GenerateVolume ? volumeOut.GetPointer() : nullptr, options.PatientPosition,
    seed ^ 0x80000000u, progress);
}
}

std::string CommandHelp(const std::string& command)
{
  if (command == "phantom")
  {
    return kPhantomHelp;
  }
  if (command == "map")
  {
    return MapCommandHelp();
  }
  if (command == "batch")
  {
    return BatchCommandHelp();
  }
  if (command == "register")
  {
    return RegisterCommandHelp();
  }
  if (command == "flythrough")
  {
    return FlyThroughCommandHelp();
  }
  if (command == "coverage")
  {
    return CoverageCommandHelp();
  }
  return std::string();
}

Arguments PhantomArguments()
{
  Arguments a;
  a.AddOption("out");
  // The defaults are the source's (vtkTubeMapPhantomOutputs.h, tubemapPhantomParameters.h).
  const PhantomParameters parameters;
  const vtkbridge::PhantomOutputOptions options;
  auto text = [](double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  std::string polyps;
  for (double d : parameters.PolypDiameters)
  {
    polyps += (polyps.empty() ? "" : ",") + text(d);
  }
  a.AddOption("seed", text(static_cast<double>(parameters.Seed)));
  a.AddOption("polyps", polyps);
  a.AddOption("collapse", text(parameters.CollapsedSegments));
  a.AddOption("fluid", text(parameters.FluidPools));
  a.AddOption("fluid-hu", text(parameters.FluidHU));
  a.AddOption("position", options.PatientPosition);
  a.AddOption("oblique", text(options.ObliqueAngle));
  a.AddOption("spacing", text(options.VolumeSpacing));
  a.AddOption("noise", text(options.NoiseSigma));
  a.AddOption("rings", text(options.RingSpacing));
  a.AddOption("ring-vertices", text(options.VerticesPerRing));
  a.AddOption("threads", "0");
  a.AddFlag("no-dicom");
  a.AddFlag("prone-pair");
  a.AddFlag("quiet");
  return a;
}

int RunPhantom(const Arguments& args)
{
  if (!args.Has("out"))
  {
    throw UsageError("tubemap phantom needs --out DIR");
  }
  const std::string out = args.String("out");
  const std::string position = args.String("position");
  static const char* const known[] = { "HFS", "HFP", "FFS", "FFP", "HFDL", "HFDR" };
  bool positionOk = false;
  for (const char* k : known)
  {
    positionOk = positionOk || position == k;
  }
  if (!positionOk)
  {
    throw UsageError("option '--position' must be HFS, HFP, FFS, FFP, HFDL or HFDR, got '" +
      position + "'");
  }
  const long long seed = args.Integer("seed", 0, 4294967295LL);
  const std::vector<double> polyps = args.DoubleList("polyps", 1e-3, 12.0);
  const long long collapse = args.Integer("collapse", 0, 1000000);
  if (collapse > PhantomParameters::MaximumCollapsedSegments)
  {
    std::ostringstream msg;
    msg << "option '--collapse' is " << collapse << "; at most "
        << PhantomParameters::MaximumCollapsedSegments << " segments can collapse (one per "
        << PhantomParameters::CollapseSlot << " mm of the shortest colon, "
        << PhantomParameters::MinimumLength << " mm, less "
        << PhantomParameters::CollapseEndClearance << " mm at either end)";
    throw UsageError(msg.str());
  }
  const double oblique = args.Double("oblique", -60.0, 60.0);
  const double spacing = args.Double("spacing", 0.1, 5.0);
  const double noise = args.Double("noise", 0.0, 500.0);
  const double rings = args.Double("rings", 0.1, 20.0);
  const long long ringVertices = args.Integer("ring-vertices", 8, 4096);
  const bool dicom = !args.Flag("no-dicom");
  const bool pair = args.Flag("prone-pair");
  const long long fluid = args.Integer("fluid", 0, PhantomParameters::MaximumFluidPools);
  const double fluidHU = args.Double("fluid-hu", 200.0, 1500.0);
  if (pair && (collapse > 0 || fluid > 0))
  {
    throw UsageError("'--collapse' and '--fluid' are not supported with '--prone-pair'");
  }
  if (fluid > 0 && position != "HFS" && position != "FFS")
  {
    throw UsageError("'--fluid' pools lie posterior, as in a supine scan: use '--position' HFS "
                     "or FFS");
  }
  if (pair && position != "HFS")
  {
    throw UsageError("'--prone-pair' writes an HFS and an HFP scan; drop '--position'");
  }
  CheckOutputFolder(out);
  Progress progress(args.Flag("quiet"));

  MakeDirectories(out);
  vtkNew<vtkTubeMapColonPhantomSource> source;
  source->SetSeed(static_cast<unsigned int>(seed));
  source->RemoveAllPolypDiameters();
  for (double d : polyps)
  {
    source->AddPolypDiameter(d);
  }
  source->SetCollapsedSegments(static_cast<int>(collapse));
  source->SetFluidPools(static_cast<int>(fluid));
  source->SetFluidHU(fluidHU);
  source->SetPatientPosition(position.c_str());
  source->SetObliqueAngle(oblique);
  source->SetVolumeSpacing(spacing);
  source->SetNoiseSigma(noise);
  source->SetRingSpacing(rings);
  source->SetVerticesPerRing(static_cast<int>(ringVertices));
  source->SetGenerateVolume(dicom);
  progress.Watch(source, "phantom");
  ClearVTKError();
  source->Update();
  if (source->GetErrorCode() != 0 || source->GetOutput(0)->GetNumberOfPoints() == 0)
  {
    const std::string err = LastVTKError();
    throw std::runtime_error("phantom: " + (err.empty() ? std::string("generation failed") : err));
  }
  progress.Finish("phantom");

  const std::string supineOut = pair ? out + "/supine" : out;
  if (pair)
  {
    vtkbridge::PhantomOutputOptions options;
    source->GetOutputOptions(options);
    options.PatientPosition = "HFP";
    MakeDirectories(out + "/prone");
    try
    {
      WriteProneScan(out + "/prone", static_cast<unsigned int>(seed), polyps, options,
        source->GetOutput(vtkTubeMapColonPhantomSource::SurfacePort), progress);
    }
    catch (const Error& e)
    {
      throw std::runtime_error(std::string("phantom: prone scan: ") + e.what());
    }
    MakeDirectories(supineOut);
  }
  WritePhantomFolder(supineOut, source->GetOutput(vtkTubeMapColonPhantomSource::SurfacePort),
    source->GetOutput(vtkTubeMapColonPhantomSource::CenterlinePort),
    source->GetOutput(vtkTubeMapColonPhantomSource::PolypsPort),
    dicom ? source->GetVolume() : nullptr, position, static_cast<unsigned int>(seed), progress);
  if (!args.Flag("quiet"))
  {
    std::fprintf(stderr, "tubemap: phantom written to %s\n", out.c_str());
  }
  return ExitOk;
}
}
}
