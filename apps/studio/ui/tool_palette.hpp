// The tool palette, built from the loaded tool plugins: one button per tool (its label and
// description from the plugin), an editor per declared parameter (colour picker, number, choice,
// switch, text), the brush size, the scope, and the colour of sketched lines. A tool plugin added
// to a plugin folder appears here without changing the studio.
#pragma once

#include <QWidget>

#include <map>

#include <lwv/tool.hpp>

#include "render/plugins/plugin_host.hpp"
#include "session/session.hpp"

class QButtonGroup;
class QComboBox;
class QFormLayout;
class QPushButton;
class QSpinBox;

namespace lwv::studio {

class ToolPalette : public QWidget {
  Q_OBJECT

 public:
  explicit ToolPalette(const kernel::PluginHost& host, QWidget* parent = nullptr);

  /// The operation a paint stroke with the current tool starts (points empty).
  kernel::ToolOperation currentOperation() const;
  QString currentTool() const { return current_; }
  QStringList toolNames() const;
  void selectTool(const QString& name);
  /// Sets a parameter of the current tool (as if edited); false for an unknown name or type.
  bool setParameter(const std::string& name, const lwv::ParameterValue& value);
  std::array<float, 3> sketchColor() const { return sketchColor_; }

 signals:
  void toolChanged(const QString& name);
  void sketchColorChanged(const std::array<float, 3>& color);

 private:
  void showParameters(const QString& tool);
  QWidget* editorFor(const lwv::ParameterSpec& spec, lwv::ParameterValue& value);

  QButtonGroup* buttons_;
  QFormLayout* form_;
  QWidget* parameters_;
  QComboBox* scope_;
  QSpinBox* brush_;
  QPushButton* sketchColorButton_;
  std::map<std::string, lwv::ToolInfo> infos_;
  std::map<std::string, lwv::ParameterValues> values_;  // per tool, kept while switching tools
  QString current_;
  std::array<float, 3> sketchColor_{1.f, 0.3f, 0.1f};
};

}  // namespace lwv::studio
