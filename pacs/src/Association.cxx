#include "Association.h"

#include "DcmtkSetup.h"
#include "NetworkFailure.h"

#include "wvc/pacs/PacsErrors.h"

#include <dcmtk/dcmnet/dul.h>

#include <unistd.h>

namespace wvc::pacs {

namespace {

void check(const OFCondition& cond, const std::string& what) {
    if (cond.bad())
        throw PacsError("cannot set up the association (" + what + ": " + cond.text() + ")");
}

void addContexts(T_ASC_Parameters* params, const std::vector<ProposedContext>& contexts) {
    if (contexts.size() > 128)
        throw PacsError("cannot propose more than 128 presentation contexts");
    T_ASC_PresentationContextID id = 1;
    for (const ProposedContext& c : contexts) {
        std::vector<const char*> syntaxes;
        for (const std::string& ts : c.transferSyntaxes)
            syntaxes.push_back(ts.c_str());
        check(ASC_addPresentationContext(params, id, c.abstractSyntax.c_str(), syntaxes.data(),
                                         int(syntaxes.size()), c.role),
              "presentation context");
        id = T_ASC_PresentationContextID(id + 2);
    }
}

std::string localHostName() {
    char name[256] = "localhost";
    ::gethostname(name, sizeof name - 1);
    name[sizeof name - 1] = '\0';
    return name;
}

} // namespace

Association::Association(const PacsNode& peer, const std::string& callingAet, int timeoutS,
                         const std::vector<ProposedContext>& contexts)
    : peer_(peer), timeoutS_(timeoutS) {
    setUpDcmtk();
    checkAeTitle(callingAet, "wvc's AE title");
    checkAeTitle(peer.aeTitle, "the PACS's AE title");
    dcmConnectionTimeout.set(Sint32(timeoutS));
    check(ASC_initializeNetwork(NET_REQUESTOR, 0, timeoutS, &net_), "network");
    T_ASC_Parameters* params = nullptr;
    OFCondition cond = ASC_createAssociationParameters(&params, kMaxReceivePdu);
    if (cond.bad()) {
        ASC_dropNetwork(&net_);
        check(cond, "parameters");
    }
    try {
        check(ASC_setAPTitles(params, callingAet.c_str(), peer.aeTitle.c_str(), nullptr),
              "AE titles");
        const std::string address = peer.host + ":" + std::to_string(peer.port);
        check(ASC_setPresentationAddresses(params, localHostName().c_str(), address.c_str()),
              "addresses");
        addContexts(params, contexts);
    } catch (...) {
        ASC_destroyAssociationParameters(&params);
        ASC_dropNetwork(&net_);
        throw;
    }
    cond = ASC_requestAssociation(net_, params, &assoc_);
    if (cond.bad()) {
        try {
            throwAssociationFailure(cond, params, peer, callingAet, timeoutS);
        } catch (...) {
            if (assoc_) {
                ASC_destroyAssociation(&assoc_); // frees params with it
            } else {
                ASC_destroyAssociationParameters(&params);
            }
            ASC_dropNetwork(&net_);
            throw;
        }
    }
    if (ASC_countAcceptedPresentationContexts(assoc_->params) == 0) {
        abort();
        close();
        throw PacsRefusedError("PACS " + peer.text() +
                               " accepted the association but none of its services wvc asked for");
    }
}

Association::~Association() {
    close();
}

void Association::close() {
    if (assoc_) {
        if (!aborted_)
            ASC_releaseAssociation(assoc_);
        ASC_destroyAssociation(&assoc_); // drops the connection, frees the parameters
    }
    if (net_)
        ASC_dropNetwork(&net_);
}

void Association::abort() {
    if (assoc_ && !aborted_)
        ASC_abortAssociation(assoc_);
    aborted_ = true;
}

T_ASC_PresentationContextID Association::accepted(const std::string& abstractSyntax) const {
    return ASC_findAcceptedPresentationContextID(assoc_, abstractSyntax.c_str());
}

T_ASC_PresentationContextID Association::accepted(const std::string& abstractSyntax,
                                                  const std::string& transferSyntax) const {
    return ASC_findAcceptedPresentationContextID(assoc_, abstractSyntax.c_str(),
                                                 transferSyntax.c_str());
}

T_ASC_PresentationContextID Association::require(const std::string& abstractSyntax,
                                                 const std::string& service) const {
    const T_ASC_PresentationContextID id = accepted(abstractSyntax);
    if (id == 0)
        throw PacsRefusedError("PACS " + peer_.text() + " does not offer " + service +
                               " to wvc (presentation context not accepted)");
    return id;
}

std::string Association::transferSyntaxOf(T_ASC_PresentationContextID id) const {
    T_ASC_PresentationContext pc;
    if (ASC_findAcceptedPresentationContext(assoc_->params, id, &pc).bad())
        return {};
    return pc.acceptedTransferSyntax;
}

} // namespace wvc::pacs
