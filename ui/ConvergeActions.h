#pragma once
// View > Converge While Still (Ctrl+R): our sides keep refining toward the reference while
// the camera rests (issue 12 item 4), and View > Converge Settings… for the frame count and
// the threshold at which it stops. Persisted in QSettings ("view/converge*"); the status bar
// shows frames, time and the last change (ComparisonScene::frameStats).
class QMenu;
class QWidget;

namespace voxlab {
class ComparisonView;
void addConvergeActions(QMenu* menu, ComparisonView* view, QWidget* parent);
} // namespace voxlab
