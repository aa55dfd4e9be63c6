// StudyPanel: the table of runs, the work-precision diagram and the export.
#include <QDir>
#include <QFileDialog>
#include <QHeaderView>
#include <QImage>
#include <QSaveFile>
#include <QStackedWidget>
#include <QTableWidget>
#include <exception>

#include "core/io/case_json.hpp"
#include "core/model/errors.hpp"
#include "core/study/runner.hpp"
#include "ui/desktop/plot_widget.hpp"
#include "ui/desktop/study_controller.hpp"
#include "ui/desktop/study_panel.hpp"
#include "ui/scene/study_plot.hpp"

namespace shellsph::desktop {

namespace {

const study::QuantityResult* find_quantity(const study::StudyRow& r, const std::string& name) {
  for (const study::QuantityResult& q : r.quantities)
    if (q.name == name) return &q;
  return nullptr;
}

// Signed error in percent, (computed - expected) / expected, as study.md writes it.
QString error_text(const study::QuantityResult* q) {
  if (!q || !q->measured) return "-";
  if (q->expected == 0) return QString::number(q->rel_error, 'g', 3);
  return QString::asprintf("%+.2f %%", 100.0 * (q->computed - q->expected) / q->expected);
}

bool succeeded(const study::StudyRow& r) {
  return r.status == "converged" || r.status == "completed";
}

QTableWidgetItem* cell(const QString& text, bool number = true) {
  auto* item = new QTableWidgetItem(text);
  if (number) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

void StudyPanel::rebuildTable() {
  const study::Study& s = controller_->study();
  const std::vector<std::string> names = study::quantity_names(s);
  QStringList headers;
  for (const study::Variation& v : s.variations)
    headers << QString::fromStdString(v.path).section('.', -1);
  const int fixed = int(headers.size());
  // The errors first after the varied values: what the study is about.
  for (const std::string& n : names) headers << QString::fromStdString(n) + tr(" error");
  headers << tr("Particles") << tr("Steps") << tr("Wall [s]") << tr("Memory [MB]") << tr("Status");
  table_->clear();
  table_->setColumnCount(int(headers.size()));
  table_->setHorizontalHeaderLabels(headers);
  for (int k = 0; k < fixed; ++k)
    table_->horizontalHeaderItem(k)->setToolTip(
        QString::fromStdString(s.variations[std::size_t(k)].path));
  table_->setRowCount(int(s.rows.size()));
  for (int row = 0; row < int(s.rows.size()); ++row) {
    const study::StudyRow& r = s.rows[std::size_t(row)];
    int col = 0;
    for (const std::string& v : r.values)
      table_->setItem(row, col++, cell(QString::fromStdString(v), false));
    for (const std::string& n : names) {
      const study::QuantityResult* q = find_quantity(r, n);
      QTableWidgetItem* item = cell(error_text(q));
      if (q && q->measured)
        item->setToolTip(
            tr("computed %1, expected %2").arg(q->computed, 0, 'g', 6).arg(q->expected, 0, 'g', 6));
      table_->setItem(row, col++, item);
    }
    table_->setItem(row, col++, cell(QString::number(r.particles)));
    table_->setItem(row, col++, cell(QString::number(r.steps)));
    table_->setItem(row, col++, cell(QString::number(r.wall_s, 'g', 3)));
    table_->setItem(row, col++, cell(QString::number(r.peak_memory_mb, 'f', 0)));
    QTableWidgetItem* status = cell(QString::fromStdString(r.status), false);
    status->setForeground(succeeded(r) ? QColor(20, 130, 40) : QColor(190, 20, 20));
    status->setToolTip(QString::fromStdString(r.message));
    table_->setItem(row, col, status);
  }
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
}

void StudyPanel::rebuildPlot() {
  const study::Study& s = controller_->study();
  if (scene::study_series(s).empty()) {  // nothing to draw yet: no empty chart
    plot_stack_->setCurrentIndex(0);
    return;
  }
  PlotData d;
  d.id = "study";
  d.tab = tr("Error vs run time");
  d.spec = scene::study_plot(s);
  plot_->setData(d);
  plot_stack_->setCurrentWidget(plot_);
}

int StudyPanel::exportTo(const QString& dir, QString* error) {
  const study::Study& s = controller_->study();
  try {
    if (s.rows.empty()) throw std::runtime_error("no study results to export");
    if (!QDir().mkpath(dir))
      throw std::runtime_error("cannot create the folder " + dir.toStdString());
    const std::string d = dir.toStdString();
    study::write_study_tables(s, d);            // study.csv, study.md: temporary file, then rename
    write_case(d + "/case.json", study_case_);  // the case the study ran
    int files = 3;
    if (plot_stack_->currentWidget() == plot_) {
      plot_stack_->setCurrentWidget(plot_);
      const QImage img = plot_->snapshot();          // the diagram as drawn by the panel
      QSaveFile f(QDir(dir).filePath("study.png"));  // writes a temporary file, renames on commit
      if (img.isNull() || !f.open(QIODevice::WriteOnly) || !img.save(&f, "PNG") || !f.commit())
        throw std::runtime_error("cannot write " + QDir(dir).filePath("study.png").toStdString());
      ++files;
    }
    return files;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return 0;
  }
}

void StudyPanel::chooseExportFolder() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export study to folder"));
  if (dir.isEmpty()) return;
  QString error;
  const int n = exportTo(dir, &error);
  if (n > 0)
    status_->setText(tr("Wrote %1 files to %2").arg(n).arg(dir));
  else
    showError(error);
}

}  // namespace shellsph::desktop
