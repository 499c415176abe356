#include "main/axis_bar.hpp"

#include "session/display_text.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabBar>
#include <QVBoxLayout>

namespace gp::ui {

QWidget* AxisBar::pageWithAxisTabs(AxisBar* bar, QWidget* view) {
    auto* page = new QWidget(bar->parentWidget());
    page->setObjectName(QStringLiteral("fingerprintPage"));
    auto* lay = new QVBoxLayout(page);
    lay->setContentsMargins(0, 0, 0, 0);
    lay->setSpacing(0);
    lay->addWidget(bar);
    lay->addWidget(view, 1);
    return page;
}

AxisBar::AxisBar(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("axisBar"));
    auto* lay = new QHBoxLayout(this);
    lay->setContentsMargins(6, 2, 6, 2);
    lay->addWidget(new QLabel(tr("Axis:"), this));
    tabs_ = new QTabBar(this);
    tabs_->setObjectName(QStringLiteral("axisTabs"));
    tabs_->setDocumentMode(true);
    tabs_->setExpanding(false);
    tabs_->setDrawBase(false);
    lay->addWidget(tabs_);
    lay->addStretch(1);
    allAxes_ = new QPushButton(tr("Analyse all axes"), this);
    allAxes_->setObjectName(QStringLiteral("allAxesButton"));
    allAxes_->setToolTip(
        tr("Analyse every axis of this recording in one run (Ctrl+F5); Esc cancels"));
    lay->addWidget(allAxes_);
    hide();
    connect(tabs_, &QTabBar::currentChanged, this, [this](int i) {
        if (!updating_ && i >= 0) emit axisSelected(i);
    });
    connect(allAxes_, &QPushButton::clicked, this, &AxisBar::analyseAllRequested);
}

void AxisBar::showDataset(const DatasetPtr& d) {
    const int n = d ? int(d->recording.channels.size()) : 0;
    updating_ = true;
    while (tabs_->count() > n) tabs_->removeTab(tabs_->count() - 1);
    while (tabs_->count() < n) tabs_->addTab(QString());
    const QColor done = palette().color(QPalette::WindowText);
    const QColor pending = palette().color(QPalette::Disabled, QPalette::WindowText);
    for (int i = 0; i < n; ++i) {
        const auto& c = d->recording.channels[i];
        const bool analysed = d->axisAnalysed(i);
        tabs_->setTabText(i, QString::fromStdString(c.name));
        tabs_->setTabTextColor(i, analysed ? done : pending);
        const auto un = unit_name(c.unit);
        tabs_->setTabToolTip(
            i, plainToolTip(tr("%1 [%2] — %3")
                                .arg(QString::fromStdString(c.name),
                                     QString::fromUtf8(un.data(), int(un.size())),
                                     analysed ? tr("analysed")
                                              : tr("not analysed yet (F5, or Analyse all axes)"))));
    }
    if (d && d->axis < n) tabs_->setCurrentIndex(d->axis);
    updating_ = false;
    setVisible(n > 1);
    if (d)
        allAxes_->setText(d->analysedAxes() >= n ? tr("Re-analyse all axes")
                                                 : tr("Analyse all axes"));
}

}   // namespace gp::ui
