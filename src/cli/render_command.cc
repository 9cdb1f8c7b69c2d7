#include "cli/render_command.h"

#include "app/render_request.h"

namespace sliderlab::cli {

int render_main(const std::vector<std::string>& args) {
  return app::run_render_command(args);
}

}  // namespace sliderlab::cli
