#pragma once
// The `format` section (docs/parameters.md, docs/formats.md "Overriding a format file's values"):
// values of a format file that a run sets with --set or a config, without a copy of the file.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/params.hpp"

namespace wavedir::io {

struct FormatOverrides {
  std::optional<double> yaw_offset_deg;  // replaces the format file's yaw_offset_deg when given
  bool any() const { return yaw_offset_deg.has_value(); }
};

// The `format` section's declarations, bound to FormatOverrides (core/param_binder.hpp).
const params::SectionBinder<FormatOverrides>& format_binder();
const params::Section& format_section();

// From a resolved config: its `format` section's values that are not null; a config without a
// `format` section overrides nothing.
FormatOverrides format_overrides_from_config(const nlohmann::json& config);

// ConfigError naming the key when `overrides` set a value but `input` is read with no format
// file (format_path empty): a canonical CSV is read as it is.
void require_format_file(const FormatOverrides& overrides, const std::string& input, const std::string& format_path);

}  // namespace wavedir::io
