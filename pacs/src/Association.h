#pragma once
/// @file Association.h
/// @brief One DICOM association with a PACS, requested on construction, released (or
/// aborted) on destruction.

#include "wvc/pacs/PacsNode.h"

#include <dcmtk/config/osconfig.h>

#include <dcmtk/dcmnet/assoc.h>
#include <dcmtk/dcmnet/dimse.h>

#include <string>
#include <vector>

namespace wvc::pacs {

/// @brief A presentation context wvc proposes.
struct ProposedContext {
    std::string abstractSyntax;
    std::vector<std::string> transferSyntaxes;
    T_ASC_SC_ROLE role = ASC_SC_ROLE_DEFAULT; ///< ASC_SC_ROLE_SCP for C-GET's storage contexts
};

/// Largest PDU wvc receives (DCMTK's maximum): fewer, larger PDUs on a retrieve.
constexpr long kMaxReceivePdu = ASC_MAXIMUMPDUSIZE;

/// @brief An open association. Throws the PacsErrors when it cannot be opened; abort() it
/// after a failure in the middle of an exchange, else the destructor releases it.
class Association {
public:
    Association(const PacsNode& peer, const std::string& callingAet, int timeoutS,
                const std::vector<ProposedContext>& contexts);
    ~Association();
    Association(const Association&) = delete;
    Association& operator=(const Association&) = delete;

    T_ASC_Association* handle() const { return assoc_; }
    const PacsNode& peer() const { return peer_; }
    int timeoutS() const { return timeoutS_; }
    /// The accepted context for `abstractSyntax` (0: none).
    T_ASC_PresentationContextID accepted(const std::string& abstractSyntax) const;
    /// The same with a preferred transfer syntax (DCMTK's choice: that one, else uncompressed).
    T_ASC_PresentationContextID accepted(const std::string& abstractSyntax,
                                         const std::string& transferSyntax) const;
    /// The accepted context or PacsRefusedError naming `service`.
    T_ASC_PresentationContextID require(const std::string& abstractSyntax,
                                        const std::string& service) const;
    /// The transfer syntax accepted on a context ("" when unknown).
    std::string transferSyntaxOf(T_ASC_PresentationContextID id) const;
    DIC_US nextMessageId() { return assoc_->nextMsgID++; }
    /// A-ABORT: after a failed exchange or a cancel. The destructor then only frees.
    void abort();

private:
    void close();

    PacsNode peer_;
    int timeoutS_;
    T_ASC_Network* net_ = nullptr;
    T_ASC_Association* assoc_ = nullptr;
    bool aborted_ = false;
};

} // namespace wvc::pacs
