#include "TransferFunction.h"

#include <QJsonArray>

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkSmartPointer.h>
#include <vtkVolumeProperty.h>

#include <algorithm>

namespace voxlab {
namespace {
double unit(double v) { return std::clamp(v, 0.0, 1.0); }

// Sorted insertion shared by colour and opacity points: one at the same x is replaced.
template <typename P> int insertSorted(std::vector<P>& points, const P& p) {
  auto it = std::lower_bound(points.begin(), points.end(), p.x,
                             [](const P& q, double x) { return q.x < x; });
  if (it != points.end() && it->x == p.x) {
    *it = p;
  } else {
    it = points.insert(it, p);
  }
  return static_cast<int>(it - points.begin());
}

// Keeps point i strictly between its neighbours (by the smallest step the range allows).
template <typename P> bool moveBetween(std::vector<P>& points, int i, P p, double lo, double hi) {
  if (i < 0 || i >= static_cast<int>(points.size())) return false;
  const double gap = (hi - lo) * 1e-6;
  const double left = i > 0 ? points[static_cast<std::size_t>(i) - 1].x + gap : lo;
  const double right = i + 1 < static_cast<int>(points.size()) ? points[static_cast<std::size_t>(i) + 1].x - gap : hi;
  p.x = std::clamp(p.x, std::min(left, right), std::max(left, right));
  points[static_cast<std::size_t>(i)] = p;
  return true;
}

template <typename P> bool removeKeepingOne(std::vector<P>& points, int i) {
  if (i < 0 || i >= static_cast<int>(points.size()) || points.size() <= 1) return false;
  points.erase(points.begin() + i);
  return true;
}
} // namespace

TransferFunction::TransferFunction(double lo, double hi) {
  setRange(lo, hi);
  color_ = {{lo_, 0, 0, 0}, {hi_, 1, 1, 1}};
  opacity_ = {{lo_, 0}, {hi_, 1}};
}

TransferFunction TransferFunction::fromPreset(const TransferPreset& preset, double lo, double hi) {
  // The preset's points in data values, unclamped, then cut to [lo, hi]: points inside are kept
  // bit for bit (a saved function reads back equal), the ends are evaluated where needed.
  const double span = hi > lo ? hi - lo : 1.0;
  auto at = [&](double x) { return preset.range == PresetRange::Relative ? lo + x * span : x; };
  TransferFunction raw;
  for (const auto& c : preset.color) raw.color_.push_back({at(c.x), unit(c.r), unit(c.g), unit(c.b)});
  for (const auto& a : preset.opacity) raw.opacity_.push_back({at(a.x), unit(a.a)});
  TransferFunction tf;
  tf.setRange(lo, hi);
  auto cut = [&](const auto& points, auto& out, auto valueAt) {
    if (points.empty()) return;
    // An end is sampled only where points reach beyond it (beyond the outer points the
    // function is constant, as in VTK, so nothing is lost otherwise).
    if (points.front().x < tf.lo_) insertSorted(out, valueAt(tf.lo_));
    if (points.back().x > tf.hi_) insertSorted(out, valueAt(tf.hi_));
    for (const auto& p : points) {
      if (p.x >= tf.lo_ && p.x <= tf.hi_) insertSorted(out, p);
    }
  };
  cut(raw.color_, tf.color_, [&](double x) { return raw.colorAt(x); });
  cut(raw.opacity_, tf.opacity_, [&](double x) { return OpacityPoint{x, raw.opacityAt(x)}; });
  if (tf.color_.empty()) tf.color_ = {{tf.lo_, 0, 0, 0}, {tf.hi_, 1, 1, 1}};
  if (tf.opacity_.empty()) tf.opacity_ = {{tf.lo_, 0}, {tf.hi_, 1}};
  tf.gradient_ = preset.gradientOpacity;
  return tf;
}

TransferFunction TransferFunction::fromVtk(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity,
                                           double lo, double hi) {
  // The function is sampled at the range ends and keeps its nodes strictly inside, so that it
  // stays exactly the same over the range even when a preset reaches beyond the data.
  TransferFunction tf;
  tf.setRange(lo, hi);
  double node[6];
  if (color && color->GetSize() > 0) {
    for (double x : {tf.lo_, tf.hi_}) {
      double rgb[3];
      color->GetColor(x, rgb);
      tf.insertColor({x, rgb[0], rgb[1], rgb[2]});
    }
    for (int i = 0; i < color->GetSize(); ++i) {
      color->GetNodeValue(i, node);
      if (node[0] > tf.lo_ && node[0] < tf.hi_) tf.insertColor({node[0], node[1], node[2], node[3]});
    }
  }
  if (opacity && opacity->GetSize() > 0) {
    for (double x : {tf.lo_, tf.hi_}) tf.insertOpacity({x, opacity->GetValue(x)});
    for (int i = 0; i < opacity->GetSize(); ++i) {
      opacity->GetNodeValue(i, node);
      if (node[0] > tf.lo_ && node[0] < tf.hi_) tf.insertOpacity({node[0], node[1]});
    }
  }
  if (tf.color_.empty()) tf.color_ = {{tf.lo_, 0, 0, 0}, {tf.hi_, 1, 1, 1}};
  if (tf.opacity_.empty()) tf.opacity_ = {{tf.lo_, 0}, {tf.hi_, 1}};
  return tf;
}

void TransferFunction::setRange(double lo, double hi) {
  lo_ = std::min(lo, hi);
  hi_ = std::max(lo, hi);
  if (hi_ == lo_) hi_ = lo_ + 1.0;
  // Clamping may land several points on one end: keep only the last of each run.
  auto clampAll = [this](auto& points) {
    for (auto& p : points) p.x = clampX(p.x);
    points.erase(std::unique(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.x == b.x; }),
                 points.end());
  };
  clampAll(color_);
  clampAll(opacity_);
}

double TransferFunction::clampX(double x) const { return std::clamp(x, lo_, hi_); }

ColorPoint TransferFunction::colorAt(double x) const {
  if (color_.empty()) return {x, 0, 0, 0};
  auto it = std::lower_bound(color_.begin(), color_.end(), x, [](const ColorPoint& q, double v) { return q.x < v; });
  if (it == color_.begin()) return {x, it->r, it->g, it->b};
  if (it == color_.end()) return {x, color_.back().r, color_.back().g, color_.back().b};
  const ColorPoint& a = *(it - 1);
  const double t = it->x > a.x ? (x - a.x) / (it->x - a.x) : 0.0;
  return {x, a.r + t * (it->r - a.r), a.g + t * (it->g - a.g), a.b + t * (it->b - a.b)};
}

double TransferFunction::opacityAt(double x) const {
  if (opacity_.empty()) return 0.0;
  auto it = std::lower_bound(opacity_.begin(), opacity_.end(), x, [](const OpacityPoint& q, double v) { return q.x < v; });
  if (it == opacity_.begin()) return it->a;
  if (it == opacity_.end()) return opacity_.back().a;
  const OpacityPoint& a = *(it - 1);
  const double t = it->x > a.x ? (x - a.x) / (it->x - a.x) : 0.0;
  return a.a + t * (it->a - a.a);
}

int TransferFunction::insertColor(ColorPoint p) {
  return insertSorted(color_, ColorPoint{clampX(p.x), unit(p.r), unit(p.g), unit(p.b)});
}

int TransferFunction::insertOpacity(OpacityPoint p) {
  return insertSorted(opacity_, OpacityPoint{clampX(p.x), unit(p.a)});
}

bool TransferFunction::moveColor(int i, ColorPoint p) {
  return moveBetween(color_, i, ColorPoint{clampX(p.x), unit(p.r), unit(p.g), unit(p.b)}, lo_, hi_);
}

bool TransferFunction::moveOpacity(int i, OpacityPoint p) {
  return moveBetween(opacity_, i, OpacityPoint{clampX(p.x), unit(p.a)}, lo_, hi_);
}

bool TransferFunction::removeColor(int i) { return removeKeepingOne(color_, i); }
bool TransferFunction::removeOpacity(int i) { return removeKeepingOne(opacity_, i); }

void TransferFunction::toVtk(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity) const {
  fillVtkColor(color, color_); // one pass (TransferPreset.h says how)
  fillVtkOpacity(opacity, opacity_);
}

void TransferFunction::applyTo(vtkVolumeProperty* property) const {
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  toVtk(color, opacity);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  if (gradient_.empty()) {
    property->DisableGradientOpacityOn();
  } else {
    auto gradient = vtkSmartPointer<vtkPiecewiseFunction>::New();
    fillVtkOpacity(gradient, gradient_);
    property->SetGradientOpacity(gradient);
    property->DisableGradientOpacityOff();
  }
}

TransferPreset TransferFunction::toPreset(const std::string& id, const std::string& name) const {
  TransferPreset p;
  p.id = id;
  p.name = name;
  p.range = PresetRange::Absolute;
  p.color = color_;
  p.opacity = opacity_;
  p.gradientOpacity = gradient_;
  return p;
}

QJsonObject TransferFunction::toJson() const { return presetToJson(toPreset("transfer", "transfer function")); }

bool TransferFunction::fromJson(const QJsonObject& json, double lo, double hi, TransferFunction& out,
                                QString& error) {
  QJsonObject named = json;
  if (!named.contains("id")) named["id"] = "transfer";
  if (!named.contains("name")) named["name"] = "transfer function";
  TransferPreset p;
  if (!parsePresetObject(named, p, error)) return false;
  out = fromPreset(p, lo, hi);
  return true;
}

bool TransferFunction::operator==(const TransferFunction& o) const {
  auto same = [](const auto& a, const auto& b, auto eq) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), eq);
  };
  auto eqC = [](const ColorPoint& a, const ColorPoint& b) { return a.x == b.x && a.r == b.r && a.g == b.g && a.b == b.b; };
  auto eqO = [](const OpacityPoint& a, const OpacityPoint& b) { return a.x == b.x && a.a == b.a; };
  return lo_ == o.lo_ && hi_ == o.hi_ && same(color_, o.color_, eqC) && same(opacity_, o.opacity_, eqO) &&
         same(gradient_, o.gradient_, eqO);
}

} // namespace voxlab
