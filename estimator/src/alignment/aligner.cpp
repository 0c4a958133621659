#include "gyrocompass/estimator/alignment/aligner.hpp"

#include <string>

#include "gyrocompass/common/text.hpp"

namespace gyrocompass::estimator {

const char* to_string(AlignmentMethod method) noexcept {
  return method == AlignmentMethod::kFilter ? "filter" : "triad";
}

std::optional<AlignmentMethod> parse_alignment_method(std::string_view text) noexcept {
  // Never throws in practice (a few bytes); a failed allocation reads as "no such name".
  std::string lower;
  try {
    lower = common::lower_case(text);
  } catch (...) {
    return std::nullopt;
  }
  if (lower == "triad") return AlignmentMethod::kTriad;
  if (lower == "filter") return AlignmentMethod::kFilter;
  return std::nullopt;
}

Aligner::Aligner(const AlignerConfig& triad, const EarthModel& earth)
    : impl_(std::in_place_type<StaticAligner>, triad, earth) {}

Aligner::Aligner(const FilterConfig& filter, const EarthModel& earth)
    : impl_(std::in_place_type<FilterAligner>, filter, earth) {}

AlignmentMethod Aligner::method() const noexcept {
  return std::holds_alternative<FilterAligner>(impl_) ? AlignmentMethod::kFilter
                                                      : AlignmentMethod::kTriad;
}

// std::get_if instead of std::visit: no bad_variant_access path in noexcept functions.
AlignmentState Aligner::add(const ImuMeasurement& m) noexcept {
  if (auto* f = std::get_if<FilterAligner>(&impl_)) return f->add(m);
  return std::get_if<StaticAligner>(&impl_)->add(m);
}

const AlignmentSolution& Aligner::solution() const noexcept {
  if (const auto* f = std::get_if<FilterAligner>(&impl_)) return f->solution();
  return std::get_if<StaticAligner>(&impl_)->solution();
}

const FilterStatus* Aligner::filter_status() const noexcept {
  const auto* filter = std::get_if<FilterAligner>(&impl_);
  return filter != nullptr ? &filter->status() : nullptr;
}

bool Aligner::add_velocity(const VelocityMeasurement& v) noexcept {
  auto* filter = std::get_if<FilterAligner>(&impl_);
  return filter != nullptr && filter->add_velocity(v);
}

bool Aligner::add_depth(const DepthMeasurement& d) noexcept {
  auto* filter = std::get_if<FilterAligner>(&impl_);
  return filter != nullptr && filter->add_depth(d);
}

const NavigationSolution* Aligner::navigation() const noexcept {
  const auto* filter = std::get_if<FilterAligner>(&impl_);
  return filter != nullptr ? &filter->navigation() : nullptr;
}

void Aligner::restart() noexcept {
  if (auto* f = std::get_if<FilterAligner>(&impl_)) {
    f->restart();
  } else {
    std::get_if<StaticAligner>(&impl_)->restart();
  }
}

void Aligner::set_earth(const EarthModel& earth) noexcept {
  if (auto* f = std::get_if<FilterAligner>(&impl_)) {
    f->set_earth(earth);
  } else {
    std::get_if<StaticAligner>(&impl_)->set_earth(earth);
  }
}

const EarthModel& Aligner::earth() const noexcept {
  if (const auto* f = std::get_if<FilterAligner>(&impl_)) return f->earth();
  return std::get_if<StaticAligner>(&impl_)->earth();
}

}  // namespace gyrocompass::estimator
