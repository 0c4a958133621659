#include "gyrocompass/estimator/alignment/aligner.hpp"

#include <cctype>
#include <string>

namespace gyrocompass::estimator {

const char* to_string(AlignmentMethod method) noexcept {
  return method == AlignmentMethod::kFilter ? "filter" : "triad";
}

std::optional<AlignmentMethod> parse_alignment_method(std::string_view text) noexcept {
  std::string lower(text.size(), '\0');
  for (std::size_t i = 0; i < text.size(); ++i) {
    lower[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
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

AlignmentState Aligner::add(const ImuMeasurement& m) noexcept {
  return std::visit([&](auto& a) { return a.add(m); }, impl_);
}

const AlignmentSolution& Aligner::solution() const noexcept {
  return std::visit([](const auto& a) -> const AlignmentSolution& { return a.solution(); }, impl_);
}

const FilterStatus* Aligner::filter_status() const noexcept {
  const auto* filter = std::get_if<FilterAligner>(&impl_);
  return filter != nullptr ? &filter->status() : nullptr;
}

void Aligner::restart() noexcept {
  std::visit([](auto& a) { a.restart(); }, impl_);
}

void Aligner::set_earth(const EarthModel& earth) noexcept {
  std::visit([&](auto& a) { a.set_earth(earth); }, impl_);
}

const EarthModel& Aligner::earth() const noexcept {
  return std::visit([](const auto& a) -> const EarthModel& { return a.earth(); }, impl_);
}

}  // namespace gyrocompass::estimator
