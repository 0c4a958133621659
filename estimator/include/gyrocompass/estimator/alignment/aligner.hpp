#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>

#include "gyrocompass/estimator/alignment/filter_aligner.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"

namespace gyrocompass::estimator {

/// The alignment methods (configuration key alignment.method).
enum class AlignmentMethod : std::uint8_t {
  kTriad = 0,   ///< StaticAligner: the paper's static TRIAD over a sliding window
  kFilter = 1,  ///< FilterAligner: still or moving base, bias states, multi-position
};
/// "triad" or "filter".
[[nodiscard]] const char* to_string(AlignmentMethod method) noexcept;
/// Parses "triad" / "filter" (case-insensitive); nullopt otherwise.
[[nodiscard]] std::optional<AlignmentMethod> parse_alignment_method(std::string_view text) noexcept;

/// One of the two aligners behind one interface, so that `run` and `align` take either.
class Aligner {
 public:
  /// StaticAligner with `triad`; throws std::invalid_argument like its constructor.
  Aligner(const AlignerConfig& triad, const EarthModel& earth);
  /// FilterAligner with `filter`; throws std::invalid_argument like its constructor.
  Aligner(const FilterConfig& filter, const EarthModel& earth);

  [[nodiscard]] AlignmentMethod method() const noexcept;
  AlignmentState add(const ImuMeasurement& m) noexcept;
  [[nodiscard]] const AlignmentSolution& solution() const noexcept;
  /// The filter's status; nullptr for triad.
  [[nodiscard]] const FilterStatus* filter_status() const noexcept;
  /// Aiding (filter only): false, and ignored, with triad.
  bool add_velocity(const VelocityMeasurement& v) noexcept;
  bool add_depth(const DepthMeasurement& d) noexcept;
  /// The filter's navigation output; nullptr for triad.
  [[nodiscard]] const NavigationSolution* navigation() const noexcept;
  void restart() noexcept;
  void set_earth(const EarthModel& earth) noexcept;
  [[nodiscard]] const EarthModel& earth() const noexcept;

 private:
  std::variant<StaticAligner, FilterAligner> impl_;
};

}  // namespace gyrocompass::estimator
