// The `format` section: each parameter declared once (docs/design.md §2, §5).
#include "wavedir/io/format_params.hpp"

#include "wavedir/core/error.hpp"
#include "wavedir/core/param_binder.hpp"

namespace wavedir::io {

const params::SectionBinder<FormatOverrides>& format_binder() {
  static const auto& binder = params::declare_section<FormatOverrides>(
      "format",
      "values of the --format file that a run overrides, so one format file serves every site (docs/formats.md)",
      [](params::SectionBinder<FormatOverrides>& b) {
        b.add("yaw_offset_deg",
              "added to the heading of a log read through --format in place of the format file's yaw_offset_deg: the "
              "site's magnetic declination, east positive; null: the format file's value (0 when it has none); given "
              "without --format it is an error (a canonical CSV is read as it is)",
              &FormatOverrides::yaw_offset_deg)
            .range(-180.0, 180.0);
      });
  return binder;
}

const params::Section& format_section() { return format_binder().section(); }

FormatOverrides format_overrides_from_config(const nlohmann::json& config) {
  if (!config.is_object() || !config.contains("format")) return {};
  return format_binder().read(config.at("format"));
}

void require_format_file(const FormatOverrides& overrides, const std::string& input, const std::string& format_path) {
  if (overrides.yaw_offset_deg && format_path.empty())
    throw ConfigError("format.yaw_offset_deg: applies to a log read through --format; " + input +
                      " is a canonical CSV, read as it is");
}

}  // namespace wavedir::io
