#include "StorageListener.h"

#include "DcmtkSetup.h"
#include "InstanceReceiver.h"

#include "wvc/pacs/PacsErrors.h"

#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/dimse.h>

#include <chrono>

namespace wvc::pacs {

namespace {

constexpr int kPollS = 1; ///< how often the thread looks at the stop flag

void reject(T_ASC_Association* assoc, T_ASC_RejectParametersReason reason) {
    T_ASC_RejectParameters rej{ASC_RESULT_REJECTEDPERMANENT, ASC_SOURCE_SERVICEUSER, reason};
    ASC_rejectAssociation(assoc, &rej);
}

void answerEcho(T_ASC_Association* assoc, T_ASC_PresentationContextID id,
                const T_DIMSE_C_EchoRQ& request) {
    DIMSE_sendEchoResponse(assoc, id, &request, STATUS_Success, nullptr);
}

} // namespace

StorageListener::StorageListener(int port, std::string ourAet, PacsNode peer, std::string folder,
                                 int timeoutS, int expected)
    : port_(port), ourAet_(std::move(ourAet)), peer_(std::move(peer)), folder_(std::move(folder)),
      timeoutS_(timeoutS), expected_(expected) {
    setUpDcmtk();
    if (port < 1 || port > 65535)
        throw InputError("--move-port must be a port from 1 to 65535");
    const OFCondition cond = ASC_initializeNetwork(NET_ACCEPTOR, port, timeoutS, &net_);
    if (cond.bad())
        throw PacsError("cannot listen on port " + std::to_string(port) + " for the C-MOVE (" +
                        cond.text() + ")");
}

StorageListener::~StorageListener() {
    stop();
    if (net_)
        ASC_dropNetwork(&net_);
}

void StorageListener::start() {
    thread_ = std::thread([this] { run(); });
}

void StorageListener::stop() {
    stopping_ = true;
    if (thread_.joinable())
        thread_.join();
}

std::vector<std::string> StorageListener::files() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return files_;
}

std::string StorageListener::failure() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return failure_;
}

void StorageListener::fail(const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failure_.empty())
        failure_ = message;
}

void StorageListener::run() {
    while (!stopping_) {
        T_ASC_Association* assoc = nullptr;
        const OFCondition cond = ASC_receiveAssociation(net_, &assoc, kMaxReceivePdu, nullptr,
                                                        nullptr, OFFalse, DUL_NOBLOCK, kPollS);
        if (cond.good() && acceptAssociation(assoc))
            serve(assoc);
        if (assoc) {
            ASC_dropSCPAssociation(assoc);
            ASC_destroyAssociation(&assoc);
        }
        if (expected_ > 0 && int(files().size()) >= expected_)
            return; // everything came: stop() need not wait for the next poll
    }
}

bool StorageListener::acceptAssociation(T_ASC_Association* assoc) {
    char calling[64] = {}, called[64] = {};
    ASC_getAPTitles(assoc->params, calling, sizeof calling, called, sizeof called, nullptr, 0);
    if (ourAet_ != called) {
        reject(assoc, ASC_REASON_SU_CALLEDAETITLENOTRECOGNIZED);
        return false;
    }
    if (peer_.aeTitle != calling) {
        reject(assoc, ASC_REASON_SU_CALLINGAETITLENOTRECOGNIZED);
        return false;
    }
    std::vector<std::string> sops = storageSopClasses();
    sops.push_back(UID_VerificationSOPClass);
    const std::vector<std::string> syntaxes = storageTransferSyntaxes();
    std::vector<const char*> sopPtrs, tsPtrs;
    for (const auto& s : sops)
        sopPtrs.push_back(s.c_str());
    for (const auto& t : syntaxes)
        tsPtrs.push_back(t.c_str());
    ASC_acceptContextsWithPreferredTransferSyntaxes(
        assoc->params, sopPtrs.data(), int(sopPtrs.size()), tsPtrs.data(), int(tsPtrs.size()));
    return ASC_acknowledgeAssociation(assoc).good();
}

void StorageListener::serve(T_ASC_Association* assoc) {
    auto lastHeard = std::chrono::steady_clock::now();
    for (;;) {
        T_DIMSE_Message message{};
        T_ASC_PresentationContextID id = 0;
        const OFCondition cond =
            DIMSE_receiveCommand(assoc, DIMSE_NONBLOCKING, kPollS, &id, &message, nullptr);
        if (cond == DIMSE_NODATAAVAILABLE) {
            const double idle =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - lastHeard).count();
            if (stopping_ || idle > timeoutS_) {
                ASC_abortAssociation(assoc);
                return;
            }
            continue;
        }
        if (cond == DUL_PEERREQUESTEDRELEASE) {
            ASC_acknowledgeRelease(assoc);
            return;
        }
        if (cond.bad()) { // aborted by the peer, or broken
            return;
        }
        lastHeard = std::chrono::steady_clock::now();
        if (message.CommandField == DIMSE_C_ECHO_RQ) {
            answerEcho(assoc, id, message.msg.CEchoRQ);
        } else if (message.CommandField == DIMSE_C_STORE_RQ) {
            try {
                std::string file =
                    receiveInstance(assoc, id, message.msg.CStoreRQ, folder_, peer_, timeoutS_);
                if (!file.empty()) {
                    std::lock_guard<std::mutex> lock(mutex_);
                    files_.push_back(std::move(file));
                }
                if (expected_ > 0 && int(files().size()) > 2 * expected_ + 16)
                    throw PacsError("the PACS sent far more images than the " +
                                    std::to_string(expected_) + " it lists for the series");
            } catch (const std::exception& e) {
                fail(e.what());
                ASC_abortAssociation(assoc);
                return;
            }
        } else {
            ASC_abortAssociation(assoc);
            return;
        }
    }
}

} // namespace wvc::pacs
