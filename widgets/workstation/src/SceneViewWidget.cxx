#include "wvc/workstation/SceneViewWidget.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QMouseEvent>
#include <QWheelEvent>

namespace wvc {

SceneViewWidget::SceneViewWidget(const QString& title, QWidget* parent)
    : QVTKOpenGLNativeWidget(parent), title_(title) {
    auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    setRenderWindow(window);
    if (auto* interactor = window->GetInteractor())
        interactor->SetInteractorStyle(nullptr);
    setMinimumSize(160, 160);
    setToolTip(title);
}

SceneViewWidget::~SceneViewWidget() = default;

void SceneViewWidget::setRenderer(vtkRenderer* renderer) {
    auto* window = renderWindow();
    if (renderer_ == renderer)
        return;
    if (renderer_)
        window->RemoveRenderer(renderer_);
    renderer_ = renderer;
    if (renderer_)
        window->AddRenderer(renderer_);
    renderNow();
}

void SceneViewWidget::renderNow() {
    if (renderWindow() && isVisible())
        renderWindow()->Render();
    update();
}

void SceneViewWidget::mousePressEvent(QMouseEvent* event) {
    pressed_ = true;
    moved_ = false;
    zoomDrag_ = event->button() == Qt::RightButton || (event->modifiers() & Qt::ShiftModifier);
    pressPos_ = lastPos_ = event->pos();
}

void SceneViewWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!pressed_)
        return;
    const QPoint d = event->pos() - lastPos_;
    if (!moved_ && (event->pos() - pressPos_).manhattanLength() < 3)
        return;
    moved_ = true;
    lastPos_ = event->pos();
    emit dragged(float(d.x()), float(d.y()), zoomDrag_);
}

void SceneViewWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (pressed_ && !moved_ && event->button() == Qt::LeftButton)
        emit clicked(event->pos());
    else if (pressed_ && !moved_ && event->button() == Qt::RightButton)
        emit contextClicked(event->pos());
    pressed_ = false;
}

void SceneViewWidget::wheelEvent(QWheelEvent* event) {
    const int steps = event->angleDelta().y() / 120;
    if (steps != 0)
        emit wheelZoomed(steps);
}

} // namespace wvc
