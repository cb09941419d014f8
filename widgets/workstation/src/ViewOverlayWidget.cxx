#include "wvc/workstation/ViewOverlayWidget.h"

#include "wvc/widgets/QtOverlayPainter.h"

#include <QEvent>
#include <QPainter>

namespace wvc {

ViewOverlayWidget::ViewOverlayWidget(QWidget* view) : QWidget(view) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setAttribute(Qt::WA_TranslucentBackground);
    setGeometry(view->rect());
    view->installEventFilter(this);
}

void ViewOverlayWidget::setOverlays(const OverlayList& overlays) {
    if (overlays == overlays_)
        return;
    overlays_ = overlays;
    update();
}

bool ViewOverlayWidget::eventFilter(QObject* watched, QEvent* event) {
    if (watched == parent() && event->type() == QEvent::Resize) {
        setGeometry(parentWidget()->rect());
        raise();
    }
    return QWidget::eventFilter(watched, event);
}

void ViewOverlayWidget::paintEvent(QPaintEvent*) {
    if (overlays_.empty())
        return;
    QPainter p(this);
    QtOverlayPainter::paint(p, overlays_);
}

} // namespace wvc
