#pragma once
// The comparison dock's "Accuracy study" panel: "Error vs time…", the Full choice (kept in
// QSettings), what the last study found, and its plot in a small dialog with "Save CSV…".
#include <QGroupBox>

class QCheckBox;
class QDialog;
class QImage;
class QLabel;
class QPushButton;

namespace voxlab {

class AccuracyStudyPanel : public QGroupBox {
  Q_OBJECT
public:
  // studySize: the side of the study's images in pixels (for the tooltip).
  AccuracyStudyPanel(int studySize, QWidget* parent = nullptr);

  bool quick() const; // the quick variant set unless "Full" is checked
  void setStatus(const QString& text);
  // Shows (and raises) the plot dialog with `plot`, titled after `label`.
  void showPlot(const QImage& plot, const QString& label);
  QDialog* plotDialog() const { return plotDialog_; }

signals:
  void runRequested();
  void saveCsvRequested(const QString& path); // the user chose where to save the study

private:
  QPushButton* run_;
  QCheckBox* full_;
  QLabel* status_;
  QDialog* plotDialog_ = nullptr;
  QLabel* plotImage_ = nullptr;
};

} // namespace voxlab
