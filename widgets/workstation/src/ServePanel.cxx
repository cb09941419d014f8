#include "wvc/workstation/ServePanel.h"

#include "wvc/core/Error.h"
#include "wvc/core/FrameSource.h"
#include "wvc/protocol/Wire.h"
#include "wvc/server/RenderWorker.h"
#include "wvc/server/StreamServer.h"
#include "wvc/workstation/SnapshotExporter.h"
#include "wvc/workstation/StudyViews.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMetaObject>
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
    std::vector<bool> cameraStops() const override { return source_.cameraStops(); }
    ComposedFrame render(const NavigationState& s, FrameSize size, ViewType main) override {
        return source_.render(s, size, main);
    }
    std::optional<ReadingSummary> readingSummary() const override {
        return source_.readingSummary();
    }
    std::optional<NavigationState> missedRegionView(const NavigationState& from) override {
        return source_.missedRegionView(from);
    }

private:
    FrameSource& source_;
};
/// What the frame-size choice offers: the settings name, the menu text, the wire size mode.
struct SizeChoice {
    const char* name;
    const char* text;
    int sizeMode; ///< -1: the viewer's choice
};
const SizeChoice kSizeChoices[] = {
    {"viewer", "as each viewer asks", -1},
    {"full", "full 480 x 576", 0},
    {"half", "half 240 x 288", 1},
    {"auto", "auto: half moving, full still", 2},
};
const char* const kCodecTexts[protocol::kCodecCount] = {"raw (uncompressed)",
                                                        "zlib (lossless)",
                                                        "png (lossless)",
                                                        "jpeg",
                                                        "fs (dithered 256 colours)",
                                                        "fs-png (dithered, png)",
                                                        "ccc (colour cells, 2 bpp)",
                                                        "ccc-zlib (colour cells + zlib)"};

QString frameSizeText(const ViewerStatus& v) {
    const QString mode = QString::fromStdString(v.sizeMode);
    if (v.frameWidth <= 0)
        return mode;
    const QString size = QString("%1x%2").arg(v.frameWidth).arg(v.frameHeight);
    return mode == "auto" ? size + " auto" : size; // full and half are plain from the size
}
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
    buildViewerSettings(form);
    button_ = new QPushButton(tr("Start serving"));
    button_->setObjectName("serveButton");
    state_ = new QLabel(tr("not serving"));
    state_->setObjectName("serveState");
    state_->setWordWrap(true);
    state_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    buildViewerTable();
    auto* column = new QVBoxLayout(body);
    column->addLayout(form);
    column->addWidget(button_);
    column->addWidget(state_);
    column->addWidget(viewers_);
    body->setMinimumWidth(440); // the viewer table shows its rate and frame columns
    setWidget(body);
    refresh_ = new QTimer(this);
    refresh_->setInterval(1000);
    connect(refresh_, &QTimer::timeout, this, &ServePanel::refreshViewers);
    connect(button_, &QPushButton::clicked, this, &ServePanel::toggle);
    connect(tls_, &QCheckBox::toggled, this, [this] { setSettingsEnabled(!isServing()); });
    setSettingsEnabled(true);
}

void ServePanel::buildViewerSettings(QFormLayout* form) {
    QSettings settings;
    frameSize_ = new QComboBox;
    frameSize_->setObjectName("serveFrameSize");
    frameSize_->setToolTip(tr("Frame size every new viewer starts with; a viewer can still "
                              "change its own afterwards"));
    const QString size = settings.value("serve/frameSize", "viewer").toString();
    for (const SizeChoice& c : kSizeChoices) {
        frameSize_->addItem(tr(c.text), QString(c.name));
        if (size == c.name)
            frameSize_->setCurrentIndex(frameSize_->count() - 1);
    }
    codec_ = new QComboBox;
    codec_->setObjectName("serveCodec");
    codec_->setToolTip(tr("Image codec every new viewer starts with; a viewer can still "
                          "change its own afterwards"));
    const QString codec = settings.value("serve/codec", "viewer").toString();
    codec_->addItem(tr("as each viewer asks"), QString("viewer"));
    for (int i = 0; i < protocol::kCodecCount; ++i) {
        const QString name = protocol::codecWireName(static_cast<std::uint8_t>(i));
        codec_->addItem(tr(kCodecTexts[i]), name);
        if (codec == name)
            codec_->setCurrentIndex(codec_->count() - 1);
    }
    form->addRow(tr("Frame size"), frameSize_);
    form->addRow(tr("Codec"), codec_);
}

void ServePanel::buildViewerTable() {
    // Six narrow columns fit the dock's default width; the address is in every cell's tooltip.
    viewers_ = new QTableWidget(0, 6);
    viewers_->setObjectName("viewerTable");
    viewers_->setHorizontalHeaderLabels(
        {tr("Viewer"), tr("Codec"), tr("Size"), tr("fps"), tr("Frames"), tr("KiB/frame")});
    viewers_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    viewers_->horizontalHeader()->setStretchLastSection(true);
    viewers_->verticalHeader()->hide();
    viewers_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    viewers_->setSelectionMode(QAbstractItemView::NoSelection);
    viewers_->setToolTip(tr("fps over the last %1 s; KiB/frame over the last %2 frames")
                             .arg(ViewerStatus::kRateWindowSeconds)
                             .arg(ViewerStatus::kRecentFrames));
}

QString ServePanel::servingText(std::size_t viewers) const {
    if (!server_)
        return tr("not serving");
    return tr("Serving on %1:%2%3\nToken: %4\nViewers connect with this address and token; "
              "%5 connected.")
        .arg(QString::fromStdString(server_->address()))
        .arg(server_->port())
        .arg(server_->tls() ? tr(" (TLS)") : QString())
        .arg(QString::fromStdString(server_->token()))
        .arg(viewers);
}

void ServePanel::setSettingsEnabled(bool enabled) {
    for (QWidget* w :
         std::initializer_list<QWidget*>{address_, port_, token_, tls_, frameSize_, codec_})
        w->setEnabled(enabled);
    cert_->setEnabled(enabled && tls_->isChecked());
    key_->setEnabled(enabled && tls_->isChecked());
}

ViewerDefaults ServePanel::viewerDefaults() const {
    ViewerDefaults defaults;
    const int size = kSizeChoices[std::max(0, frameSize_->currentIndex())].sizeMode;
    if (size >= 0)
        defaults.sizeMode = static_cast<std::uint8_t>(size);
    if (const auto codec =
            protocol::parseCodecWireName(codec_->currentData().toString().toStdString()))
        defaults.codec = *codec;
    return defaults;
}

void ServePanel::rememberSettings() const {
    QSettings settings;
    settings.setValue("serve/address", address_->text());
    settings.setValue("serve/port", port_->value());
    settings.setValue("serve/frameSize", frameSize_->currentData().toString());
    settings.setValue("serve/codec", codec_->currentData().toString());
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
    config.viewerDefaults = viewerDefaults();
    config.onBookmark = [this](const ViewerBookmark& b) { // the command thread
        QMetaObject::invokeMethod(
            this, [this, b] { emit viewerBookmarked(b); }, Qt::QueuedConnection);
    };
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
    rememberSettings();
    state_->setText(servingText(0));
    setSettingsEnabled(false);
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
    setSettingsEnabled(true);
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

std::vector<ViewerStatus> ServePanel::viewers() const {
    return server_ ? server_->viewers() : std::vector<ViewerStatus>{};
}

void ServePanel::refreshViewers() {
    const std::vector<ViewerStatus> list = viewers();
    viewers_->setRowCount(static_cast<int>(list.size()));
    for (int row = 0; row < static_cast<int>(list.size()); ++row) {
        const ViewerStatus& v = list[size_t(row)];
        const QString who = v.name.empty()
                                ? tr("#%1").arg(v.clientId)
                                : tr("#%1 %2").arg(v.clientId).arg(QString::fromStdString(v.name));
        const QStringList cells = {who,
                                   QString::fromStdString(v.codecName),
                                   frameSizeText(v),
                                   QString::number(v.framesPerSecond, 'f', 1),
                                   QString::number(v.framesSent),
                                   QString::number(v.bytesPerFrame / 1024.0, 'f', 1)};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            item->setToolTip(
                tr("viewer %1 at %2, %3 frames")
                    .arg(who, QString::fromStdString(v.peer), QString::fromStdString(v.sizeMode)));
            if (col >= 3 && col <= 5)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            viewers_->setItem(row, col, item);
        }
    }
    state_->setText(servingText(list.size()));
}

} // namespace wvc
