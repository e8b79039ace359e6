// A third-party VoxLab mapper: average-intensity projection (AIP), the mean of the values a ray
// samples inside the volume, shown through the colour transfer function. It needs only VTK and
// MapperPlugin.h, and reaches VoxLab through the one exported function at the bottom of this
// file. VTK 9.1's AVERAGE_INTENSITY_BLEND exists only in the GPU mapper (vtkVolumeMapper.h),
// so this casts its rays itself on the CPU: one ray per pixel, midpoint samples every
// `sample_distance` along the part of the ray inside the volume's box, trilinear values.
#include "MapperPlugin.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkRayCastImageDisplayHelper.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtkVolume.h>
#include <vtkVolumeMapper.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

class AverageIntensityMapper : public vtkVolumeMapper {
public:
  static AverageIntensityMapper* New();
  vtkTypeMacro(AverageIntensityMapper, vtkVolumeMapper);

  double SampleDistance = 0.5;      // world units, from VoxLab's technique
  double LowerFraction = 0.0;       // samples below this fraction of the value range are left out
  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* w) override { this->Display->ReleaseGraphicsResources(w); }

protected:
  AverageIntensityMapper() {
    this->BlendMode = vtkVolumeMapper::AVERAGE_INTENSITY_BLEND; // what VoxLab's corner label names
    this->Display = vtkRayCastImageDisplayHelper::New();        // the OpenGL one, by VTK's factory
    this->Display->SetPreMultipliedColors(1);
  }
  ~AverageIntensityMapper() override { this->Display->Delete(); }

private:
  void CacheValues(vtkImageData* input);
  float Value(double x, double y, double z) const; // trilinear, index space, inside the box

  vtkRayCastImageDisplayHelper* Display;
  std::vector<float> Values; // the input's first component as float
  int Dims[3] = {0, 0, 0};
  vtkMTimeType ValuesTime = 0;
  vtkImageData* ValuesOf = nullptr;
  std::vector<unsigned char> Image;
};
vtkStandardNewMacro(AverageIntensityMapper);

void AverageIntensityMapper::CacheValues(vtkImageData* input) {
  if (this->ValuesOf == input && this->ValuesTime >= input->GetMTime()) return;
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  input->GetDimensions(this->Dims);
  const vtkIdType n = scalars ? scalars->GetNumberOfTuples() : 0;
  this->Values.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i) this->Values[static_cast<std::size_t>(i)] = static_cast<float>(scalars->GetComponent(i, 0));
  this->ValuesOf = input;
  this->ValuesTime = input->GetMTime();
}

float AverageIntensityMapper::Value(double x, double y, double z) const {
  const int nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
  const int i = std::clamp(static_cast<int>(x), 0, std::max(0, nx - 2));
  const int j = std::clamp(static_cast<int>(y), 0, std::max(0, ny - 2));
  const int k = std::clamp(static_cast<int>(z), 0, std::max(0, nz - 2));
  const double fx = std::clamp(x - i, 0.0, 1.0), fy = std::clamp(y - j, 0.0, 1.0), fz = std::clamp(z - k, 0.0, 1.0);
  const int di = nx > 1 ? 1 : 0, dj = ny > 1 ? nx : 0, dk = nz > 1 ? nx * ny : 0;
  const float* v = this->Values.data() + (static_cast<std::size_t>(k) * ny + j) * nx + i;
  const double c00 = v[0] + fx * (v[di] - v[0]), c10 = v[dj] + fx * (v[dj + di] - v[dj]);
  const double c01 = v[dk] + fx * (v[dk + di] - v[dk]), c11 = v[dk + dj] + fx * (v[dk + dj + di] - v[dk + dj]);
  const double c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
  return static_cast<float>(c0 + fz * (c1 - c0));
}

void AverageIntensityMapper::Render(vtkRenderer* ren, vtkVolume* vol) {
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input || !input->GetPointData()->GetScalars()) return;
  this->CacheValues(input);
  if (this->Values.empty()) return;
  const int W = std::max(1, ren->GetSize()[0]), H = std::max(1, ren->GetSize()[1]);

  // Pixel -> world ray from the camera; world -> index space of the volume.
  vtkNew<vtkMatrix4x4> worldFromNdc;
  worldFromNdc->DeepCopy(ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(double(W) / H, -1, 1));
  vtkNew<vtkMatrix4x4> ndcFromWorld;
  ndcFromWorld->DeepCopy(worldFromNdc);
  worldFromNdc->Invert();
  double spacing[3], origin[3];
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  vtkNew<vtkMatrix4x4> dataFromIndex;
  for (int a = 0; a < 3; ++a) {
    dataFromIndex->SetElement(a, a, spacing[a]);
    dataFromIndex->SetElement(a, 3, origin[a]);
  }
  vtkNew<vtkMatrix4x4> worldFromIndex;
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), dataFromIndex, worldFromIndex);
  double nearest = 1.0; // the box corner nearest the camera, as a depth for the image
  for (int c = 0; c < 8; ++c) {
    const double ci[4] = {(c & 1) ? Dims[0] - 1.0 : 0.0, (c & 2) ? Dims[1] - 1.0 : 0.0, (c & 4) ? Dims[2] - 1.0 : 0.0, 1};
    double w[4], n[4];
    worldFromIndex->MultiplyPoint(ci, w);
    ndcFromWorld->MultiplyPoint(w, n);
    nearest = n[3] > 0 ? std::min(nearest, 0.5 * (n[2] / n[3] + 1.0)) : 0.0;
  }
  vtkNew<vtkMatrix4x4> indexFromWorld;
  vtkMatrix4x4::Invert(worldFromIndex, indexFromWorld);

  vtkVolumeProperty* property = vol->GetProperty();
  vtkColorTransferFunction* color = property->GetRGBTransferFunction(0);
  double range[2];
  input->GetPointData()->GetScalars()->GetRange(range, 0);
  const double lowest = range[0] + this->LowerFraction * (range[1] - range[0]);
  const double step = this->SampleDistance > 0 ? this->SampleDistance : 0.5 * std::min({spacing[0], spacing[1], spacing[2]});
  const double hi[3] = {Dims[0] - 1.0, Dims[1] - 1.0, Dims[2] - 1.0};
  this->Image.assign(static_cast<std::size_t>(W) * H * 4, 0);
  unsigned char* image = this->Image.data();

  auto toWorld = [&](double nx, double ny, double nz, double out[3]) {
    const double p[4] = {nx, ny, nz, 1.0};
    double w[4];
    worldFromNdc->MultiplyPoint(p, w);
    for (int a = 0; a < 3; ++a) out[a] = w[a] / w[3];
  };
  auto toIndex = [&](const double w[3], double out[3]) {
    const double p[4] = {w[0], w[1], w[2], 1.0};
    double q[4];
    indexFromWorld->MultiplyPoint(p, q);
    for (int a = 0; a < 3; ++a) out[a] = q[a];
  };
  vtkSMPTools::For(0, H, [&](vtkIdType y0, vtkIdType y1) {
    for (vtkIdType y = y0; y < y1; ++y) {
      for (int x = 0; x < W; ++x) {
        double a[3], b[3];
        const double nx = 2.0 * (x + 0.5) / W - 1.0, ny = 2.0 * (y + 0.5) / H - 1.0;
        toWorld(nx, ny, -1.0, a);
        toWorld(nx, ny, 1.0, b);
        double dir[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
        for (double& d : dir) d /= len;
        double ia[3], ib[3], id[3];
        toIndex(a, ia);
        const double one[3] = {a[0] + dir[0], a[1] + dir[1], a[2] + dir[2]};
        toIndex(one, ib);
        for (int k = 0; k < 3; ++k) id[k] = ib[k] - ia[k]; // index change per world unit
        double t0 = 0.0, t1 = len;                           // slab test against [0, dims - 1]
        for (int k = 0; k < 3 && t0 <= t1; ++k) {
          if (std::fabs(id[k]) < 1e-12) {
            if (ia[k] < 0 || ia[k] > hi[k]) t1 = -1;
            continue;
          }
          double ta = (0 - ia[k]) / id[k], tb = (hi[k] - ia[k]) / id[k];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        if (!(t1 > t0)) continue;
        const long n = std::max(1L, static_cast<long>((t1 - t0) / step));
        const double dt = (t1 - t0) / n;
        double sum = 0;
        long counted = 0;
        for (long s = 0; s < n; ++s) {
          const double t = t0 + (s + 0.5) * dt;
          const float v = this->Value(ia[0] + t * id[0], ia[1] + t * id[1], ia[2] + t * id[2]);
          if (v >= lowest) {
            sum += v;
            ++counted;
          }
        }
        if (counted == 0) continue;
        double rgb[3];
        color->GetColor(sum / counted, rgb);
        unsigned char* px = image + (static_cast<std::size_t>(y) * W + x) * 4;
        for (int c = 0; c < 3; ++c) px[c] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(rgb[c], 0.0, 1.0)));
        px[3] = 255;
      }
    }
  });
  int size[2] = {W, H}, origin2[2] = {0, 0};
  this->Display->RenderTexture(vol, ren, size, size, size, origin2, static_cast<float>(std::clamp(nearest, 0.0, 1.0)),
                               image);
}

// ---- the plugin interface --------------------------------------------------------------------

vtkVolumeMapper* create(const voxlab_technique_v1* technique) {
  AverageIntensityMapper* m = AverageIntensityMapper::New();
  if (technique && technique->sample_distance > 0) m->SampleDistance = technique->sample_distance;
  return m;
}

int configure(vtkVolumeMapper* mapper, const voxlab_technique_v1* technique) {
  auto* m = AverageIntensityMapper::SafeDownCast(mapper);
  if (!m) return 0;
  if (technique->sample_distance > 0) m->SampleDistance = technique->sample_distance;
  m->Modified();
  return 0; // no VoxLab mode is an average: every mode renders the fallback, "average intensity"
}

const voxlab_setting_v1 kSettings[] = {
    {"lower_fraction", "Lower cut-off", "samples below this fraction of the value range are left out (air in CT)",
     0.0, 0.0, 1.0},
};

int setSetting(vtkVolumeMapper* mapper, const char* key, double value) {
  auto* m = AverageIntensityMapper::SafeDownCast(mapper);
  if (!m || std::strcmp(key, "lower_fraction") != 0 || !(value >= 0.0 && value <= 1.0)) return 0;
  m->LowerFraction = value;
  m->Modified();
  return 1;
}

} // namespace

extern "C" VOXLAB_PLUGIN_EXPORT const voxlab_mapper_v1* voxlab_mapper_plugin_v1(void) {
  static const voxlab_mapper_v1 description = {
      VOXLAB_MAPPER_PLUGIN_API_VERSION,
      "aip",
      "Average intensity (example plugin)",
      "Mean value along each ray through the colour transfer function (examples/mapper-plugin)",
      0u, // no VoxLab mode; see configure
      "average intensity",
      0, // ignores the cutting plane
      create,
      configure,
      kSettings,
      static_cast<int>(sizeof kSettings / sizeof kSettings[0]),
      setSetting,
  };
  return &description;
}
