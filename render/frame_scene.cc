#include "render/frame_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/label_placement.h"
#include "render/trace_sample.h"

namespace sliderlab::render {
namespace {

using sim::TraceRow;

constexpr Color kFrameBackground{0.08, 0.09, 0.11};
constexpr Color kSkyTop{0.15, 0.17, 0.21};
constexpr Color kSkyBottom{0.30, 0.32, 0.36};
constexpr Color kBase{0.24, 0.25, 0.28};
constexpr Color kRail{0.72, 0.74, 0.78};
constexpr Color kEndStop{0.13, 0.13, 0.15};
constexpr Color kTick{0.80, 0.82, 0.86};
constexpr Color kSlider{0.95, 0.55, 0.15};
constexpr Color kGhost{0.25, 0.85, 0.95};
constexpr Color kCommand{0.35, 0.85, 0.35};
constexpr Color kFriction{0.95, 0.28, 0.25};
constexpr Color kEstimate{0.85, 0.45, 0.98};
constexpr Color kText{0.92, 0.93, 0.95};
constexpr Color kDimText{0.62, 0.64, 0.68};
constexpr Color kPanel{0.11, 0.12, 0.15};
constexpr Color kGrid{0.26, 0.28, 0.32};

// 1, 2 or 5 times a power of ten, near `rough`.
double nice_step(double rough) {
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  const double mantissa = rough / power;
  return (mantissa < 1.5 ? 1 : mantissa < 3.5 ? 2 : mantissa < 7.5 ? 5 : 10) * power;
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

// where the slider is drawn: the motor on a two-mass rig, else p
double slider_x(const sim::Trace& trace, const TraceRow& row) {
  return trace.extras & sim::kTraceLoad ? row.p_motor : row.p;
}

// The rail shows every p and r_p of every lane, and a rig's load body and anchor (drawn a
// link to the right: sized with the props of the rail without them).
SceneLayout make_layout(const std::vector<Lane>& lanes, const RenderOptions& options) {
  double lo = INFINITY;
  double hi = -INFINITY;
  bool compliant = false;
  for (const Lane& lane : lanes) {
    compliant = compliant || (lane.trace.extras & (sim::kTraceLoad | sim::kTraceAnchor));
    for (const TraceRow& row : lane.trace.rows) {
      lo = std::min({lo, row.p, row.r_p});
      hi = std::max({hi, row.p, row.r_p});
    }
  }
  const int count = static_cast<int>(lanes.size());
  SceneLayout layout(options.width, options.height, count, lo, hi);
  if (!compliant) return layout;
  double right = hi;
  for (const Lane& lane : lanes) {
    const double link = compliance_link(layout.props(), lane.trace);
    for (const TraceRow& row : lane.trace.rows)
      right = std::max(right, compliance_extent(layout.props(), row, lane.trace.extras,
                                                slider_x(lane.trace, row), link));
  }
  return SceneLayout(options.width, options.height, count, lo, right);
}

}  // namespace

SceneBuilder::SceneBuilder(const std::vector<Lane>& source, const RenderOptions& options)
    : timeline_(make_timeline(source, options)), layout_(make_layout(source, options)) {
  hud_face_ = fonts_.add_face(dejavu_font_path(true, false), layout_.hud_font_px());
  small_face_ = fonts_.add_face(dejavu_font_path(true, false), layout_.small_font_px());
  title_face_ = fonts_.add_face(dejavu_font_path(false, true), layout_.hud_font_px());
  fonts_.pack();

  double max_force = 0;
  const Range position_range =
      value_range(source, timeline_.start, timeline_.end, {&TraceRow::p, &TraceRow::r_p}, 1e-3);
  const Range friction_range =
      value_range(source, timeline_.start, timeline_.end, {&TraceRow::F, &TraceRow::F_hat}, 1e-2);
  for (size_t i = 0; i < source.size(); ++i) {
    LaneSource lane;
    lane.label = source[i].label;
    lane.trace = source[i].trace;
    lane.link = compliance_link(layout_.props(), lane.trace);
    lane.command_is_delayed = std::any_of(lane.trace.rows.begin(), lane.trace.rows.end(),
                                          [](const TraceRow& row) { return row.u_delayed != 0; });
    for (const TraceRow& row : lane.trace.rows)
      max_force =
          std::max({max_force, std::abs(command(lane, row)), std::abs(row.F), std::abs(row.F_hat)});
    const auto make_chart =
        [&](const PixelRect& panel, const Range& range, bool friction,
            std::initializer_list<std::pair<double TraceRow::*, Color>> fields) {
          StripChart chart;
          chart.panel = panel;
          chart.plot = plot_area(panel, layout_.small_font_px());
          chart.range = range;
          chart.friction = friction;
          for (const auto& [field, color] : fields)
            chart.series.push_back({color, chart_polyline(lane.trace, field, timeline_.start,
                                                          timeline_.end, chart.plot, range)});
          return chart;
        };
    const int index = static_cast<int>(i);
    charts_.push_back({make_chart(layout_.position_chart_rect(index), position_range, false,
                                  {{&TraceRow::r_p, kGhost}, {&TraceRow::p, kSlider}}),
                       make_chart(layout_.friction_chart_rect(index), friction_range, true,
                                  {{&TraceRow::F, kFriction}, {&TraceRow::F_hat, kEstimate}})});
    lanes_.push_back(std::move(lane));
  }
  metres_per_newton_ = layout_.props().arrow_max_length / (max_force > 0 ? max_force : 1.0);
  const Props& props = layout_.props();
  tick_step_ = nice_step((props.rail_x_max - props.rail_x_min) / 12);
}

void SceneBuilder::build(double t, FrameScene& scene) const {
  const int lane_count = layout_.lane_count();
  scene.t = t;
  scene.lanes.resize(lanes_.size());
  scene.under.clear();
  scene.over.clear();

  // backdrops and panels cover the whole frame
  Painter2D under(fonts_, scene.under);
  for (int lane = 0; lane < lane_count; ++lane) build_backdrop(lane, under);
  const int lanes_bottom = lane_count * layout_.lane_rect(0).height;
  under.quad(0, lanes_bottom, layout_.width(), layout_.height(), rgba8(kFrameBackground));

  for (int lane = 0; lane < lane_count; ++lane)
    build_lane(lane, t, scene.lanes[static_cast<size_t>(lane)]);

  Painter2D over(fonts_, scene.over);
  for (int lane = 0; lane < lane_count; ++lane) {
    const LaneScene& lane_scene = scene.lanes[static_cast<size_t>(lane)];
    const LaneCharts& charts = charts_[static_cast<size_t>(lane)];
    build_labels(lane, lane_scene, over);
    build_hud(lane, lane_scene.now, over);
    build_chart_labels(charts.position, lane_scene.chart_columns[0], over);
    build_chart_labels(charts.friction, lane_scene.chart_columns[1], over);
  }
}

void SceneBuilder::build_backdrop(int index, Painter2D& under) const {
  const PixelRect scene = layout_.scene_rect(index);
  under.quad(scene.x, scene.y, scene.x + scene.width, scene.y + scene.height, rgba8(kSkyTop),
             rgba8(kSkyBottom));
  const PixelRect hud = layout_.hud_rect(index);
  under.quad(hud.x, hud.y, hud.x + hud.width, hud.y + hud.height, rgba8(kPanel));
  const LaneCharts& charts = charts_[static_cast<size_t>(index)];
  for (const StripChart* chart : {&charts.position, &charts.friction}) {
    const PixelRect& panel = chart->panel;
    const PixelRect& plot = chart->plot;
    under.quad(panel.x, panel.y, panel.x + panel.width, panel.y + panel.height, rgba8(kPanel));
    under.outline(plot.x - 1, plot.y - 1, plot.x + plot.width + 1, plot.y + plot.height + 1,
                  rgba8(kGrid));
    if (chart->range.lo < 0 && chart->range.hi > 0) {
      const double zero =
          std::floor(plot.y + plot.height * chart->range.hi / (chart->range.hi - chart->range.lo));
      under.quad(plot.x, zero, plot.x + plot.width, zero + 1, rgba8(kGrid));
    }
  }
  if (index > 0) {
    // a dividing band between lanes
    const PixelRect rect = layout_.lane_rect(index);
    under.quad(0, rect.y, layout_.width(), rect.y + 2, rgba8(kFrameBackground));
  }
}

void SceneBuilder::build_lane(int index, double t, LaneScene& scene) const {
  const Props& props = layout_.props();
  const LaneSource& lane = lanes_[static_cast<size_t>(index)];
  const LaneCharts& charts = charts_[static_cast<size_t>(index)];
  const TraceRow now = sample_at(lane.trace, t);
  scene.label = lane.label;
  scene.now = now;
  scene.chart_columns = {chart_columns(charts.position.plot, timeline_.start, timeline_.end, t),
                         chart_columns(charts.friction.plot, timeline_.start, timeline_.end, t)};

  // the slider at p (the motor on a two-mass rig), flat-shaded so its front face has one
  // colour; a load body, an anchor and their springs beside it
  const double half_width = 0.5 * props.slider_width;
  const double half_depth = 0.5 * props.slider_depth;
  const double body_x = slider_x(lane.trace, now);
  scene.slider = slider_box(props, body_x, kSlider);
  scene.compliance = compliance_scene(props, now, lane.trace.extras, body_x, lane.link);
  const auto arrow = [&](double force, double y, const Color& color) {
    return Arrow{force, body_x, force * metres_per_newton_, y, 0, props.arrow_thickness, color};
  };
  scene.command = arrow(command(lane, now), props.arrow_y_command, kCommand);
  // on a two-mass rig each body's own friction at that body (F, the HUD's, is their sum)
  const bool two_mass = (lane.trace.extras & sim::kTraceLoad) != 0;
  scene.friction = arrow(-(two_mass ? now.F_motor : now.F), props.arrow_y_friction, kFriction);
  if (two_mass && scene.compliance.load) {
    const double load_x = 0.5 * (scene.compliance.load->lo.x + scene.compliance.load->hi.x);
    scene.load_friction = Arrow{-now.F_load,
                                load_x,
                                -now.F_load * metres_per_newton_,
                                props.arrow_y_friction,
                                0,
                                props.arrow_thickness,
                                kFriction};
  }
  scene.estimate = arrow(-now.F_hat, props.arrow_y_estimate, kEstimate);
  // the reference: a ghost outline of the slider, slightly larger so it shows around it
  const double grow = 1.1;
  scene.reference_ghost = {
      {now.r_p - grow * half_width, 0, -grow * half_depth},
      {now.r_p + grow * half_width, grow * props.slider_height, grow * half_depth},
      kGhost};

  Mesh3D& mesh = scene.mesh;
  mesh.clear();
  const double base_top = -props.rail_height;
  const double base_bottom = base_top - props.base_height;
  const double half_base = 0.5 * props.base_depth;
  const double overhang = 0.02 * (props.rail_x_max - props.rail_x_min);
  mesh.box({{props.rail_x_min - overhang, base_bottom, -half_base},
            {props.rail_x_max + overhang, base_top, half_base},
            kBase});
  mesh.box({{props.rail_x_min, -props.rail_height, -0.5 * props.rail_depth},
            {props.rail_x_max, 0, 0.5 * props.rail_depth},
            kRail});
  const double stop = 0.25 * props.slider_width;
  for (const double x : {props.rail_x_min - stop, props.rail_x_max})
    mesh.box({{x, 0, -0.5 * props.rail_depth},
              {x + stop, 0.5 * props.slider_height, 0.5 * props.rail_depth},
              kEndStop});
  mesh.box(scene.slider);
  for (const auto& part : {scene.compliance.load, scene.compliance.anchor})
    if (part) mesh.box(*part);
  for (const ComplianceScene::Spring& spring : scene.compliance.springs)
    add_spring(mesh, spring, 0.5 * props.slider_height, half_depth, 0.2 * props.slider_height,
               kTick);
  for (const Arrow* force : {&scene.command, &scene.friction, &scene.estimate}) mesh.arrow(*force);
  if (scene.load_friction) mesh.arrow(*scene.load_friction);
  mesh.box_edges(scene.reference_ghost);

  // the scale and the reference pointer on the base plate's front face
  const Vec3 none{};
  const double first_tick = std::ceil(props.rail_x_min / tick_step_) * tick_step_;
  for (double x = first_tick; x <= props.rail_x_max; x += tick_step_) {
    const bool major = std::abs(std::remainder(x, 5 * tick_step_)) < 1e-6 * tick_step_;
    const double top = base_bottom + (major ? 0.22 : 0.12) * props.slider_height;
    mesh.overlay_lines.push_back(Mesh3D::vertex(x, base_bottom, half_base, none, rgba8(kTick)));
    mesh.overlay_lines.push_back(Mesh3D::vertex(x, top, half_base, none, rgba8(kTick)));
  }
  mesh.overlay.insert(mesh.overlay.end(),
                      {Mesh3D::vertex(now.r_p, props.pointer_tip_y, half_base, none, rgba8(kGhost)),
                       Mesh3D::vertex(now.r_p - props.pointer_half_width, props.pointer_base_y,
                                      half_base, none, rgba8(kGhost)),
                       Mesh3D::vertex(now.r_p + props.pointer_half_width, props.pointer_base_y,
                                      half_base, none, rgba8(kGhost))});
}

void SceneBuilder::build_labels(int index, const LaneScene& scene, Painter2D& over) const {
  const Props& props = layout_.props();
  const PixelRect rect = layout_.scene_rect(index);
  const int px = fonts_.pixel_height(small_face_);
  const double ascent = fonts_.ascent(small_face_);
  const auto image_box = [&](const Vec3& lo, const Vec3& hi) {
    TextBox box{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const double x : {lo.x, hi.x})
      for (const double y : {lo.y, hi.y})
        for (const double z : {lo.z, hi.z}) {
          const ImagePoint p = layout_.project(index, {x, y, z});
          box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x),
                 std::max(box.y1, p.y)};
        }
    return box;
  };

  // the lane's name goes in the top-left corner; labels keep clear of it and of the slider
  const int title_px = fonts_.pixel_height(title_face_);
  const double pad = 0.35 * title_px;
  const double title_right = rect.x + over.text_width(title_face_, scene.label) + 2 * pad;
  const double title_bottom = rect.y + title_px + pad;
  std::vector<TextBox> taken = {{double(rect.x), double(rect.y), title_right, title_bottom},
                                image_box(scene.slider.lo, scene.slider.hi)};

  // values of the scale's major ticks, under the base plate where there is room
  const double base_bottom = -props.rail_height - props.base_height;
  const double half_base = 0.5 * props.base_depth;
  const double major_step = 5 * tick_step_;
  for (double x = std::ceil(props.rail_x_min / major_step) * major_step; x <= props.rail_x_max;
       x += major_step) {
    const ImagePoint foot = layout_.project(index, {x, base_bottom, half_base});
    const double baseline = foot.y + 2 + ascent;
    if (baseline - ascent + px > rect.y + rect.height) break;
    const std::string text = format("%.3g", std::abs(x) < 1e-9 * major_step ? 0.0 : x);
    const double width = over.text_width(small_face_, text);
    const double left = foot.x - 0.5 * width;
    const TextBox box{left, baseline - ascent, left + width, baseline - ascent + px};
    if (std::any_of(taken.begin(), taken.end(),
                    [&](const TextBox& o) { return box.intersects(o); }))
      continue;
    over.text(small_face_, left, baseline, text, rgba8(kDimText));
    taken.push_back(box);
  }

  // beside each arrow's tip, on the side it points to, else at the free spot nearest that
  // (clear of the title, the slider, the scale's values, the labels before it and, where
  // there is room, the arrows); the friction arrows show the force on the body (-F), their
  // labels show F as the HUD does
  std::vector<TextBox> arrows;
  std::vector<const Arrow*> drawn = {&scene.command, &scene.friction, &scene.estimate};
  if (scene.load_friction) drawn.push_back(&*scene.load_friction);
  for (const Arrow* arrow : drawn) {
    const double half = 0.5 * arrow->thickness;
    const double x0 = std::min(arrow->x0, arrow->x0 + arrow->length);
    const double x1 = std::max(arrow->x0, arrow->x0 + arrow->length);
    arrows.push_back(image_box({x0, arrow->y - 2 * half, -half}, {x1, arrow->y + 2 * half, half}));
  }
  const TextBox bounds{rect.x + 2.0, double(rect.y), rect.x + rect.width - 2.0,
                       double(rect.y + rect.height)};
  const auto label = [&](const char* name, double value, const Arrow& arrow) {
    const ImagePoint tip = layout_.project(index, {arrow.x0 + arrow.length, arrow.y, 0});
    const std::string text = std::string(name) + format(" %.2f N", value);
    const double width = over.text_width(small_face_, text);
    const double x = arrow.length >= 0 ? tip.x + 0.4 * px : tip.x - 0.4 * px - width;
    const double y = tip.y + 0.35 * ascent - ascent;
    std::vector<TextBox> avoid = taken;
    avoid.insert(avoid.end(), arrows.begin(), arrows.end());
    std::optional<TextBox> spot = place_box(width, px, x, y, bounds, avoid, 1.0);
    if (!spot) spot = place_box(width, px, x, y, bounds, taken, 1.0);
    if (!spot) return;  // no room in this view: the HUD carries F and F̂
    over.text(small_face_, spot->x0, spot->y0 + ascent, text, rgba8(arrow.color));
    taken.push_back(*spot);
  };
  label("u", scene.command.force, scene.command);
  // on a two-mass rig the motor's friction and the load's, each at its body
  label(scene.load_friction ? "F_m" : "F", -scene.friction.force, scene.friction);
  if (scene.load_friction) label("F_l", -scene.load_friction->force, *scene.load_friction);
  label("F\u0302", scene.now.F_hat, scene.estimate);

  over.quad(rect.x, rect.y, title_right, title_bottom, rgba8(kFrameBackground, 0.7));
  over.text(title_face_, rect.x + pad, rect.y + 0.5 * pad + fonts_.ascent(title_face_), scene.label,
            rgba8(kText));
}

void SceneBuilder::build_hud(int index, const TraceRow& now, Painter2D& over) const {
  const PixelRect rect = layout_.hud_rect(index);
  const struct {
    const char* name;
    std::string value;
    Color color;
  } lines[] = {
      {"t  ", format("%9.3f s", now.t), kText},
      {"r_p", format("%+9.4f m", now.r_p), kGhost},
      {"p  ", format("%+9.4f m", now.p), kSlider},
      {"e  ", format("%+9.4f m", now.r_p - now.p), kText},
      {"F  ", format("%+9.3f N", now.F), kFriction},
      {"F\u0302  ", format("%+9.3f N", now.F_hat), kEstimate},
  };
  const int px = fonts_.pixel_height(hud_face_);
  const double line_height = std::min(1.25 * px, rect.height / 6.4);
  const double x = rect.x + 0.5 * px;
  double baseline = rect.y + 0.5 * (rect.height - 6 * line_height) + fonts_.ascent(hud_face_);
  for (const auto& line : lines) {
    over.text(hud_face_, x, baseline, std::string(line.name) + line.value, rgba8(line.color));
    baseline += line_height;
  }
}

void SceneBuilder::build_chart_labels(const StripChart& chart, int columns, Painter2D& over) const {
  const PixelRect& plot = chart.plot;
  over.quad(plot.x + columns - 1, plot.y, plot.x + columns, plot.y + plot.height,
            rgba8(kText, 0.6));

  // axis values left of the plot, times and legend below it
  const int px = fonts_.pixel_height(small_face_);
  const double ascent = fonts_.ascent(small_face_);
  const Rgba8 dim = rgba8(kDimText);
  const auto right_aligned = [&](double right, double baseline, const std::string& text) {
    over.text(small_face_, right - over.text_width(small_face_, text), baseline, text, dim);
  };
  const double label_right = plot.x - 0.3 * px;
  right_aligned(label_right, plot.y + ascent, format("%.3g", chart.range.hi));
  right_aligned(label_right, plot.y + plot.height, format("%.3g", chart.range.lo));
  const double below = plot.y + plot.height + 2 + ascent;
  over.text(small_face_, plot.x, below, format("%.3g s", timeline_.start), dim);
  right_aligned(plot.x + plot.width, below, format("%.3g s", timeline_.end));

  const std::pair<std::string, Color> legend[2][3] = {
      {{"position m  ", kDimText}, {"p  ", kSlider}, {"r_p", kGhost}},
      {{"friction N  ", kDimText}, {"F  ", kFriction}, {"F\u0302", kEstimate}}};
  const auto& entries = legend[chart.friction ? 1 : 0];
  double width = 0;
  for (const auto& [text, color] : entries) width += over.text_width(small_face_, text);
  double x = std::round(plot.x + 0.5 * (plot.width - width));
  for (const auto& [text, color] : entries) {
    over.text(small_face_, x, below, text, rgba8(color));
    x += over.text_width(small_face_, text);
  }
}

}  // namespace sliderlab::render
