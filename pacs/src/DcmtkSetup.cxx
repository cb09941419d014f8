#include "DcmtkSetup.h"

#include "wvc/core/Error.h"

#include <dcmtk/config/osconfig.h> // first, as DCMTK asks

#include <dcmtk/dcmdata/dcdict.h>
#include <dcmtk/oflog/oflog.h>

#include <csignal>
#include <cstdlib>
#include <mutex>

namespace wvc::pacs {

void setUpDcmtk() {
    static std::once_flag once;
    std::call_once(once, [] {
        OFLog::configure(OFLogger::OFF_LOG_LEVEL);
        ::setenv("TCP_NODELAY", "1", 0); // 0: a value the user set wins
        std::signal(SIGPIPE, SIG_IGN);   // a PACS that hangs up is an error, not a kill
    });
    if (!dcmDataDict.isDictionaryLoaded())
        throw Error(Error::Kind::Internal,
                    "the DICOM data dictionary is not loaded (DCMTK's dicom.dic; set DCMDICTPATH)");
}

} // namespace wvc::pacs
