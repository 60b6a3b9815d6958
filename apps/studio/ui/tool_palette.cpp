#include "ui/tool_palette.hpp"

#include <QButtonGroup>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include "core/common/input_error.hpp"

namespace lwv::studio {

namespace {

QColor toQColor(const std::array<float, 3>& c) { return QColor::fromRgbF(c[0], c[1], c[2]); }

void paintSwatch(QPushButton* button, const std::array<float, 3>& c) {
  QPixmap swatch(28, 16);
  swatch.fill(toQColor(c));
  button->setIcon(QIcon(swatch));
  button->setIconSize(swatch.size());
}

// A colour button: shows the colour, opens a colour dialog, and calls back with the choice.
QPushButton* colourButton(QWidget* parent, std::array<float, 3> initial, std::function<void(std::array<float, 3>)> chosen) {
  auto* button = new QPushButton(parent);
  paintSwatch(button, initial);
  QObject::connect(button, &QPushButton::clicked, button, [button, chosen, initial]() mutable {
    const QColor c = QColorDialog::getColor(toQColor(initial), button, QObject::tr("Colour"));
    if (!c.isValid()) return;
    initial = {static_cast<float>(c.redF()), static_cast<float>(c.greenF()), static_cast<float>(c.blueF())};
    paintSwatch(button, initial);
    chosen(initial);
  });
  return button;
}

}  // namespace

ToolPalette::ToolPalette(const kernel::PluginHost& host, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* tools = new QGroupBox(tr("Tools"), this);
  auto* grid = new QGridLayout(tools);
  buttons_ = new QButtonGroup(this);
  buttons_->setExclusive(true);
  int i = 0;
  for (const auto& name : host.names(lwv::PluginKind::Tool)) {
    lwv::ToolInfo info;
    try {
      info = host.create<lwv::PluginKind::Tool>(name)->info();
    } catch (const std::exception&) {
      continue;  // a tool whose factory fails is listed by `lwv plugins`, not offered here
    }
    infos_[name] = info;
    for (const auto& spec : info.parameters) values_[name][spec.name] = lwv::defaultValue(spec);
    auto* button = new QToolButton(tools);
    button->setText(QString::fromStdString(info.label.empty() ? name : info.label));
    button->setToolTip(QString::fromStdString(info.description));
    button->setObjectName(QString::fromStdString("tool:" + name));
    button->setCheckable(true);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    button->setProperty("tool", QString::fromStdString(name));
    buttons_->addButton(button);
    grid->addWidget(button, i / 2, i % 2);
    ++i;
  }
  layout->addWidget(tools);
  connect(buttons_, &QButtonGroup::buttonClicked, this, [this](QAbstractButton* b) { selectTool(b->property("tool").toString()); });

  auto* stroke = new QGroupBox(tr("Stroke"), this);
  auto* strokeForm = new QFormLayout(stroke);
  scope_ = new QComboBox(stroke);
  scope_->addItem(tr("Automatic (group if any)"));
  scope_->addItem(tr("Local"));
  scope_->addItem(tr("Group"));
  scope_->addItem(tr("Global"));
  scope_->setToolTip(tr("Which branches a stroke edits: the one under it, its group, or all"));
  strokeForm->addRow(tr("Scope"), scope_);
  brush_ = new QSpinBox(stroke);
  brush_->setRange(1, 200);
  brush_->setValue(kernel::kDefaultBrush);
  brush_->setSuffix(tr(" px"));
  brush_->setToolTip(tr("How far around the stroke the painted region may grow"));
  strokeForm->addRow(tr("Brush"), brush_);
  sketchColorButton_ = colourButton(stroke, sketchColor_, [this](std::array<float, 3> c) {
    sketchColor_ = c;
    emit sketchColorChanged(c);
  });
  sketchColorButton_->setToolTip(tr("The colour of sketched lines (sketch mode)"));
  strokeForm->addRow(tr("Line colour"), sketchColorButton_);
  layout->addWidget(stroke);

  auto* params = new QGroupBox(tr("Parameters"), this);
  form_ = new QFormLayout(params);
  parameters_ = params;
  layout->addWidget(params);
  layout->addStretch(1);

  const auto names = toolNames();
  if (!names.isEmpty()) selectTool(names.contains("colorize") ? QString("colorize") : names.front());
}

QStringList ToolPalette::toolNames() const {
  QStringList out;
  for (const auto& [name, info] : infos_) out << QString::fromStdString(name);
  return out;
}

void ToolPalette::selectTool(const QString& name) {
  if (!infos_.count(name.toStdString())) return;
  current_ = name;
  for (auto* b : buttons_->buttons()) b->setChecked(b->property("tool").toString() == name);
  showParameters(name);
  emit toolChanged(name);
}

void ToolPalette::showParameters(const QString& tool) {
  while (form_->rowCount() > 0) form_->removeRow(0);
  const auto& info = infos_.at(tool.toStdString());
  auto& values = values_[tool.toStdString()];
  for (const auto& spec : info.parameters) {
    QWidget* editor = editorFor(spec, values[spec.name]);
    editor->setToolTip(QString::fromStdString(spec.description));
    editor->setObjectName(QString::fromStdString("parameter:" + spec.name));
    form_->addRow(QString::fromStdString(spec.label.empty() ? spec.name : spec.label), editor);
  }
  parameters_->setVisible(!info.parameters.empty());
}

QWidget* ToolPalette::editorFor(const lwv::ParameterSpec& spec, lwv::ParameterValue& value) {
  switch (spec.type) {
    case lwv::ParameterType::Number: {
      auto* box = new QDoubleSpinBox(parameters_);
      box->setRange(spec.minValue, spec.maxValue);
      box->setDecimals(spec.maxValue - spec.minValue <= 10 ? 2 : 1);
      box->setSingleStep((spec.maxValue - spec.minValue) / 20.0);
      box->setValue(std::get<double>(value));
      connect(box, &QDoubleSpinBox::valueChanged, this, [&value](double v) { value = v; });
      return box;
    }
    case lwv::ParameterType::Color:
      return colourButton(parameters_, std::get<std::array<float, 3>>(value), [&value](std::array<float, 3> c) { value = c; });
    case lwv::ParameterType::Choice: {
      auto* box = new QComboBox(parameters_);
      for (const auto& c : spec.choices) box->addItem(QString::fromStdString(c));
      box->setCurrentText(QString::fromStdString(std::get<std::string>(value)));
      connect(box, &QComboBox::currentTextChanged, this, [&value](const QString& t) { value = t.toStdString(); });
      return box;
    }
    case lwv::ParameterType::Boolean: {
      auto* box = new QCheckBox(parameters_);
      box->setChecked(std::get<bool>(value));
      connect(box, &QCheckBox::toggled, this, [&value](bool on) { value = on; });
      return box;
    }
    case lwv::ParameterType::Text: {
      auto* line = new QLineEdit(QString::fromStdString(std::get<std::string>(value)), parameters_);
      connect(line, &QLineEdit::textChanged, this, [&value](const QString& t) { value = t.toStdString(); });
      return line;
    }
  }
  return new QLabel(tr("(unsupported)"), parameters_);
}

bool ToolPalette::setParameter(const std::string& name, const lwv::ParameterValue& value) {
  auto& values = values_[current_.toStdString()];
  const auto it = values.find(name);
  if (it == values.end() || it->second.index() != value.index()) return false;
  it->second = value;
  showParameters(current_);
  return true;
}

kernel::ToolOperation ToolPalette::currentOperation() const {
  kernel::ToolOperation op;
  op.tool = current_.toStdString();
  if (const auto it = values_.find(op.tool); it != values_.end()) op.parameters = it->second;
  switch (scope_->currentIndex()) {
    case 1: op.scope = lwv::Scope::Local; break;
    case 2: op.scope = lwv::Scope::Group; break;
    case 3: op.scope = lwv::Scope::Global; break;
    default: break;
  }
  op.brush = brush_->value();
  return op;
}

}  // namespace lwv::studio
