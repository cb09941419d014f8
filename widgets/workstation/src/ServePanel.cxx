#include "wvc/workstation/ServePanel.h"

#include "wvc/core/Error.h"
#include "wvc/core/FrameSource.h"
#include "wvc/server/RenderWorker.h"
#include "wvc/server/StreamServer.h"
#include "wvc/workstation/SnapshotExporter.h"
#include "wvc/workstation/StudyViews.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <QCheckBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace wvc {

namespace {
/// Lends the workstation's composed-frame renderer to the server's RenderWorker.
class BorrowedFrameSource : public FrameSource {
public:
    explicit BorrowedFrameSource(FrameSource& source) : source_(source) {}
    int cameraCount() const override { return source_.cameraCount(); }
    ComposedFrame render(const NavigationState& s, FrameSize size, ViewType main) override {
        return source_.render(s, size, main);
    }

private:
    FrameSource& source_;
};
} // namespace

ServePanel::ServePanel(WorkstationWindow* window)
    : QDockWidget(tr("Serve handheld viewers"), window), window_(window) {
    setObjectName("servePanel");
    auto* body = new QWidget(this);
    auto* form = new QFormLayout;
    QSettings settings;
    address_ = new QLineEdit(settings.value("serve/address", "127.0.0.1").toString());
    address_->setToolTip(tr("127.0.0.1 serves this machine only; use the Wi-Fi address to "
                            "serve handheld viewers"));
    port_ = new QSpinBox;
    port_->setRange(0, 65535);
    port_->setValue(settings.value("serve/port", 7878).toInt());
    port_->setSpecialValueText(tr("any free port"));
    token_ = new QLineEdit;
    token_->setPlaceholderText(tr("random per start"));
    tls_ = new QCheckBox(tr("TLS"));
    cert_ = new QLineEdit(settings.value("serve/cert").toString());
    cert_->setPlaceholderText(tr("certificate (PEM)"));
    key_ = new QLineEdit(settings.value("serve/key").toString());
    key_->setPlaceholderText(tr("private key (PEM)"));
    form->addRow(tr("Listen on"), address_);
    form->addRow(tr("Port"), port_);
    form->addRow(tr("Token"), token_);
    form->addRow(tls_);
    form->addRow(tr("Certificate"), cert_);
    form->addRow(tr("Key"), key_);
    button_ = new QPushButton(tr("Start serving"));
    button_->setObjectName("serveButton");
    state_ = new QLabel(tr("not serving"));
    state_->setObjectName("serveState");
    state_->setWordWrap(true);
    state_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    viewers_ = new QTableWidget(0, 1);
    viewers_->setHorizontalHeaderLabels({tr("Connected viewers")});
    viewers_->horizontalHeader()->setStretchLastSection(true);
    auto* column = new QVBoxLayout(body);
    column->addLayout(form);
    column->addWidget(button_);
    column->addWidget(state_);
    column->addWidget(viewers_);
    setWidget(body);
    refresh_ = new QTimer(this);
    refresh_->setInterval(1000);
    connect(refresh_, &QTimer::timeout, this, &ServePanel::refreshViewers);
    connect(button_, &QPushButton::clicked, this, &ServePanel::toggle);
}

ServePanel::~ServePanel() {
    stopServing();
}

void ServePanel::toggle() {
    if (isServing()) {
        stopServing();
        return;
    }
    const QString error = startServing();
    if (!error.isEmpty())
        state_->setText(tr("Could not start: %1").arg(error));
}

QString ServePanel::startServing() {
    if (isServing())
        return {};
    FrameSource* source = window_->exporter()->frameSource();
    if (!source)
        return tr("open a study first");
    ServerConfig config;
    config.listenAddress = address_->text().trimmed().toStdString();
    config.port = static_cast<std::uint16_t>(port_->value());
    config.token = token_->text().trimmed().toStdString();
    if (tls_->isChecked()) {
        config.tlsCertPath = cert_->text().trimmed().toStdString();
        config.tlsKeyPath = key_->text().trimmed().toStdString();
    }
    const Study& study = window_->views()->study();
    config.study.name = QFileInfo(window_->studyFolder()).fileName().toStdString();
    for (int i = 0; i < 3; ++i) {
        config.study.dims[i] = study.info.dims[i];
        config.study.spacingMm[i] = static_cast<float>(study.info.spacingMm[i]);
    }
    config.study.centerlineLengthMm = static_cast<float>(study.info.centerlineLengthMm);
    try {
        worker_ = std::make_unique<RenderWorker>(
            window_, [source] { return std::make_unique<BorrowedFrameSource>(*source); });
        server_ = std::make_unique<StreamServer>(config, *worker_);
        server_->start();
    } catch (const std::exception& e) {
        server_.reset();
        worker_.reset();
        return QString::fromStdString(e.what());
    }
    QSettings settings;
    settings.setValue("serve/address", address_->text());
    settings.setValue("serve/port", port_->value());
    state_->setText(readyLine());
    button_->setText(tr("Stop serving"));
    refresh_->start();
    emit servingChanged(true);
    return {};
}

void ServePanel::stopServing() {
    if (!server_)
        return;
    server_->stop();
    server_.reset();
    worker_.reset();
    refresh_->stop();
    viewers_->setRowCount(0);
    state_->setText(tr("not serving"));
    button_->setText(tr("Start serving"));
    emit servingChanged(false);
}

QString ServePanel::readyLine() const {
    return server_ ? QString::fromStdString(server_->readyLine()) : QString();
}

int ServePanel::viewerCount() const {
    return server_ ? server_->clientCount() : 0;
}

void ServePanel::refreshViewers() {
    const int n = viewerCount();
    viewers_->setRowCount(n);
    for (int i = 0; i < n; ++i)
        viewers_->setItem(i, 0, new QTableWidgetItem(tr("viewer %1").arg(i + 1)));
}

} // namespace wvc
