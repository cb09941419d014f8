/// findings_edit_loop STUDY_DIR: adds findings one after another (and edits every third),
/// printing "added N" after each write returned, until killed. Used by the kill -9 test.
#include "wvc/findings/FindingsStore.h"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    if (argc != 2)
        return 2;
    wvc::FindingsStore store(argv[1]);
    for (int n = 1;; ++n) {
        wvc::Finding f;
        f.positionMm = {double(n), 2.0 * n, -double(n)};
        f.sizeMm = 4.0 + n % 10;
        f.note = std::string(200 + n % 50, 'x'); // a few kB of file per write
        const int id = store.add(f);
        if (n % 3 == 0) {
            wvc::Finding edited = *store.find(id);
            edited.note = "edited";
            store.update(edited);
        }
        std::printf("added %d\n", id);
        std::fflush(stdout);
    }
}
