// README.md's keyboard table is the window's shortcuts, whole and in the code's order: every
// action with a shortcut, walked menu by menu in the order the menus add them (File, Edit,
// View and its submenus, Presets, Help), then any with a shortcut outside the menus. A new or
// changed shortcut fails this test until the table says so. To rewrite the table between its
// markers in README.md, run
//   VOXLAB_UPDATE_README=1 xvfb-run -a build/<yours>/tests/voxlab_ui_tests "[shortcuts]"
// then review and commit README.md. The expected table is also written to
// tests/output/shortcut-table.md on every run.
#include "MainWindow.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QAction>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QSet>
#include <QTextStream>

#include <cstdlib>

using namespace voxlab;

namespace {

constexpr const char* kBegin = "<!-- shortcuts:begin";
constexpr const char* kEnd = "<!-- shortcuts:end -->";

// A menu text as shown: mnemonics ("&Open") and an accelerator column ("\tCtrl+O") removed.
QString shown(QString text) {
  text = text.section('\t', 0, 0);
  text.replace("&&", QChar(0x1)).remove('&').replace(QChar(0x1), "&");
  return text.replace('|', "\\|");
}

QString keys(const QAction* a) {
  QStringList k;
  for (const QKeySequence& s : a->shortcuts()) k << s.toString(QKeySequence::PortableText);
  return k.join(" or ");
}

void walk(const QMenu* menu, const QString& path, QStringList& rows, QSet<const QAction*>& seen) {
  for (const QAction* a : menu->actions()) {
    if (a->isSeparator()) continue;
    seen.insert(a);
    const QString where = path + " > " + shown(a->text());
    if (a->menu()) {
      walk(a->menu(), where, rows, seen);
    } else if (!a->shortcuts().isEmpty()) {
      rows << "| " + keys(a) + " | " + where + " |";
    }
  }
}

// The table rows the window's actions call for.
QStringList shortcutRows(const MainWindow& window) {
  QStringList rows;
  QSet<const QAction*> seen;
  for (const QAction* top : window.menuBar()->actions()) {
    if (top->menu()) walk(top->menu(), shown(top->text()), rows, seen);
  }
  for (const QAction* a : window.findChildren<QAction*>()) {
    if (!seen.contains(a) && !a->shortcuts().isEmpty() && !a->text().isEmpty()) {
      rows << "| " + keys(a) + " | " + shown(a->text()) + " (no menu) |";
    }
  }
  return rows;
}

} // namespace

TEST_CASE("README's shortcut table lists every shortcut of the window in the code's order", "[ui][shortcuts]") {
  testing::app();
  MainWindow window(testing::cpuWindowOptions());
  const QStringList expected = shortcutRows(window);
  REQUIRE(expected.size() >= 20); // File, Edit, View, Presets and Help all have shortcuts

  QFile out(QStringLiteral(VOXLAB_TEST_OUTPUT) + "/shortcut-table.md");
  if (out.open(QIODevice::WriteOnly | QIODevice::Text)) {
    QTextStream(&out) << "| key | menu entry |\n|---|---|\n" << expected.join('\n') << '\n';
  }

  QFile readme(QStringLiteral(VOXLAB_README));
  REQUIRE(readme.open(QIODevice::ReadOnly | QIODevice::Text));
  const QStringList lines = QString::fromUtf8(readme.readAll()).split('\n');
  readme.close();
  qsizetype begin = -1, end = -1;
  for (qsizetype i = 0; i < lines.size(); ++i) {
    if (begin < 0 && lines[i].startsWith(kBegin)) begin = i;
    if (begin >= 0 && lines[i].startsWith(kEnd)) {
      end = i;
      break;
    }
  }
  INFO("README.md needs the table between a line starting '" << kBegin << "' and '" << kEnd << "'");
  REQUIRE(begin >= 0);
  REQUIRE(end > begin);
  qsizetype header = begin; // the begin marker's comment may run over several lines
  while (header < end && !lines[header].contains("-->")) ++header;
  REQUIRE(header < end);
  QStringList table;
  for (qsizetype i = header + 1; i < end; ++i) {
    if (lines[i].startsWith("| ") && !lines[i].startsWith("| key |")) table << lines[i];
  }

  if (table != expected && std::getenv("VOXLAB_UPDATE_README")) {
    QStringList rewritten = lines.mid(0, header + 1);
    rewritten << "| key | menu entry |" << "|---|---|";
    rewritten += expected;
    rewritten += lines.mid(end);
    REQUIRE(readme.open(QIODevice::WriteOnly | QIODevice::Text | QIODevice::Truncate));
    readme.write(rewritten.join('\n').toUtf8());
    readme.close();
    WARN("rewrote the shortcut table in " << VOXLAB_README << ": review and commit it");
    table = expected;
  }
  for (qsizetype i = 0; i < std::max(table.size(), expected.size()); ++i) {
    INFO("row " << i + 1 << " (the whole expected table is in tests/output/shortcut-table.md; "
                "VOXLAB_UPDATE_README=1 rewrites README.md)");
    CHECK((i < table.size() ? table[i] : QString("(missing)")).toStdString() ==
          (i < expected.size() ? expected[i] : QString("(none)")).toStdString());
  }

  // No key is taken twice: Qt ignores an ambiguous shortcut on every action that has it.
  QSet<QString> taken;
  for (const QAction* a : window.findChildren<QAction*>()) {
    for (const QKeySequence& s : a->shortcuts()) {
      const QString k = s.toString(QKeySequence::PortableText);
      INFO("shortcut " << k.toStdString() << " of '" << shown(a->text()).toStdString() << "'");
      CHECK(!taken.contains(k));
      taken.insert(k);
    }
  }
}
