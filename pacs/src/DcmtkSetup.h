#pragma once
/// @file DcmtkSetup.h
/// @brief Process-wide DCMTK settings wvc needs before its first association.

namespace wvc::pacs {

/// Once per process: silences DCMTK's own log (it would print patient data at debug level;
/// failures reach the user as exceptions), disables Nagle's algorithm on DICOM sockets
/// (TCP_NODELAY=1 unless the environment already sets it: DCMTK 3.6.2 and later leave
/// Nagle on, which costs one delayed ACK, about 40 ms, per image on a retrieve), and checks
/// ignores SIGPIPE (a peer that hangs up mid-write is an error, not the end of wvc), checks
/// that the DICOM data dictionary is loaded (throws wvc::Error Internal when it is not).
void setUpDcmtk();

} // namespace wvc::pacs
