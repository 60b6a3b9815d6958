// lwv apply BUNDLE --session S.json --out IMAGE.png [view flags] [render flags] [--dump-tf TF.json] [--labels-out L.raw]
//           [--report R.json]
#include <iostream>

#include "bundle/bundle.hpp"
#include "commands/command.hpp"
#include "commands/number_options.hpp"
#include "commands/render_options.hpp"
#include "core/common/input_error.hpp"
#include "editing/annotations.hpp"
#include "bundle/susan_cache.hpp"
#include "editing/edit_document.hpp"
#include "features/histogram2d.hpp"
#include "core/image/png_writer.hpp"
#include "core/io/atomic_file.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"
#include "session/operation_report.hpp"
#include "session/editing_session.hpp"
#include "session/session.hpp"
#include "editing/sketch/ghost_camera.hpp"
#include "editing/sketch/sketch_operations.hpp"

namespace lwv::cli {

namespace {

// The 2-D widgets the session ends with are drawn over their property, computed only now that the
// session asks for it (SUSAN takes seconds on a CT; cached beside the bundle as lwv render
// --tf2d caches it). The field is returned: the renderer reads it while it lives.
kernel::FeatureField showWidgets2D(kernel::Bundle& bundle, const std::string& file, const kernel::EditDocument& document,
                                   kernel::RendererSession& renderer) {
  const kernel::TransferFunction2DSpec& widgets = document.widgets2D();
  if (widgets.function.empty()) return {};
  kernel::FeatureField property = widgets.property == "susan" ? kernel::susanFeature(kernel::ensureSusan(bundle, file, widgets.susan))
                                                             : kernel::gradientMagnitude(bundle.volume);
  renderer.setProperty(property.values.data(), kernel::propertyKey(widgets));
  renderer.setTables(document.table());  // (a new scene needs its table)
  renderer.setLitSpheres(document.litSpheres().styles, document.litSpheres().light);
  return property;
}

}  // namespace

Command addApplyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("apply", "Apply a scripted editing session to a bundle and render the result");
  struct Options {
    std::string bundle, session, out, dumpTf, ghostOut, labelsOut, report;
    double ghostAzimuth = 0, ghostElevation = 0, ghostZoom = 1;
    std::vector<double> ghostPan{0, 0};
    ViewOptions view;
    RenderOptions render;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("BUNDLE", o->bundle, "A bundle made by lwv preprocess")->required();
  cmd->add_option("--session", o->session, "Session JSON: {\"version\":1,\"operations\":[...]}")->required();
  cmd->add_option("-o,--out", o->out, "PNG of the edited volume")->required();
  cmd->add_option("--dump-tf", o->dumpTf, "Also write the final local transfer functions (deterministic JSON text)");
  cmd->add_option("--labels-out", o->labelsOut,
                  "Also write the labelled volume after the session's splits (uint16 branch ids, as lwv labels writes)");
  cmd->add_option("--report", o->report,
                  "Also write what each operation hit and changed: {\"operations\":[{\"index\",\"kind\",\"branches\",\"bins\",\"pixels\",\"note\"}]}");
  cmd->add_option("--ghost-out", o->ghostOut, "Also write the ghost view (opened by an arrow) as its own PNG");
  cmd->add_option("--ghost-azimuth", o->ghostAzimuth, "The ghost view's own camera: azimuth (degrees)")->check(within(kernel::ranges::kAzimuth));
  cmd->add_option("--ghost-elevation", o->ghostElevation, "... elevation (degrees)")->check(within(kernel::ranges::kElevation));
  cmd->add_option("--ghost-zoom", o->ghostZoom, "... zoom (1 frames the ghost view's branches)")->check(within(kernel::ranges::kZoom));
  cmd->add_option("--ghost-pan", o->ghostPan, "... pan X,Y (in radii of the branches' bounding sphere, along the view's right and up)")
      ->delimiter(',')
      ->expected(2)
      ->check(within(kernel::ranges::kPan));
  o->view.addTo(*cmd);
  o->view.addPresetTo(*cmd);
  o->render.addTo(*cmd);
  return {cmd, [o] {
    for (const auto& output : {o->out, o->ghostOut, o->dumpTf, o->labelsOut, o->report}) kernel::refuseOutputOverInput(output, {o->bundle, o->session, o->render.tf});
    kernel::Bundle bundle = kernel::readBundle(o->bundle);  // (not const: the 2-D widgets' SUSAN field is cached in it)
    kernel::PluginHost host;
    host.loadFrom(kernel::defaultPluginFolders());
    const kernel::Session session = kernel::readSession(o->session, host, o->view.viewport());
    const auto spec = o->render.transferFunction(bundle.volume);
    kernel::EditingSession editing(host, bundle, o->render.renderer, kernel::tableFrom(spec, bundle.branches.size()));
    kernel::EditDocument& document = editing.document();
    kernel::RendererSession& renderer = editing.renderer();
    renderer.setView(o->view.camera(bundle.volume, o->bundle), o->view.viewport(), o->render.settings());
    std::vector<kernel::OperationReport> report;
    editing.run(session, o->session, o->report.empty() ? nullptr : &report);
    const kernel::FeatureField property = showWidgets2D(bundle, o->bundle, document, renderer);
    lwv::Image main = renderer.render();  // in the session's last view, if it set one
    kernel::drawAnnotations(main, document.annotations(), renderer.camera(), renderer.viewport(), bundle.volume.spacing);
    lwv::Image ghost;
    if (!o->ghostOut.empty()) {  // the ghost view: its own camera, only its branches
      renderer.setTables(kernel::ghostViewTable(document, o->ghostOut));
      kernel::SessionView ghostView;  // framing the ghost view's branches, not the whole volume
      ghostView.width = o->view.width, ghostView.height = o->view.height, ghostView.orthographic = o->view.ortho;
      ghostView.azimuth = o->ghostAzimuth, ghostView.elevation = o->ghostElevation, ghostView.zoom = o->ghostZoom;
      ghostView.panX = o->ghostPan[0], ghostView.panY = o->ghostPan[1];
      const lwv::Camera ghostCamera =
          kernel::ghostCamera(renderer.labels(), document.sets().ghostView, bundle.volume.spacing, ghostView);
      renderer.setView(ghostCamera, ghostView.viewport(), o->render.settings());
      ghost = renderer.render();
      kernel::drawAnnotations(ghost, document.annotations(), ghostCamera, ghostView.viewport(), bundle.volume.spacing);
    }
    kernel::OutputBatch outputs;  // all or none: no image is left behind when --dump-tf fails
    outputs.add(o->out, kernel::encodePng(main, o->out));
    if (!o->ghostOut.empty()) outputs.add(o->ghostOut, kernel::encodePng(ghost, o->ghostOut));
    if (!o->dumpTf.empty()) outputs.add(o->dumpTf, kernel::dumpTables(document.table(), document.widgets2D()));
    if (!o->report.empty()) outputs.add(o->report, kernel::reportJson(report));
    if (!o->labelsOut.empty()) {
      const lwv::LabelView labels = renderer.labels();
      outputs.add(o->labelsOut, std::string_view(reinterpret_cast<const char*>(labels.data), labels.size() * sizeof(lwv::BranchId)));
    }
    outputs.commit();
    return 0;
  }};
}

}  // namespace lwv::cli
