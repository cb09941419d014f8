#include "PhantomNifti.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <vtkCallbackCommand.h>
#include <vtkExecutive.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>

#include <cmath>
#include <cstdio>
#include <sys/stat.h>
#include <vector>
#include <zlib.h>

namespace wvc {

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string extensionOf(const std::string& path) {
    return endsWith(path, ".nii.gz") ? ".nii.gz" : ".nii";
}

/// RAS matrix of an LPS grid with identity axes, acting on `index * spacing`.
vtkNew<vtkMatrix4x4> rasMatrix(const double originLps[3]) {
    vtkNew<vtkMatrix4x4> m;
    m->Identity();
    m->SetElement(0, 0, -1.0);
    m->SetElement(1, 1, -1.0);
    m->SetElement(0, 3, -originLps[0]);
    m->SetElement(1, 3, -originLps[1]);
    m->SetElement(2, 3, originLps[2]);
    return m;
}

bool isPhantomRotation(vtkMatrix4x4* m) {
    const double expected[3] = {-1.0, -1.0, 1.0};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (std::fabs(m->GetElement(r, c) - (r == c ? expected[r] : 0.0)) > 1e-4)
                return false;
    return true;
}

void keepError(vtkObject*, unsigned long, void* clientData, void* callData) {
    auto* message = static_cast<std::string*>(clientData);
    if (message->empty() && callData)
        *message = static_cast<const char*>(callData);
}

/// Routes the VTK errors of `algorithm` and its executive into `message` (instead of the
/// output window), so a failure becomes one exception with one clear line.
void captureErrors(vtkAlgorithm* algorithm, vtkCallbackCommand* callback, std::string* message) {
    callback->SetCallback(keepError);
    callback->SetClientData(message);
    algorithm->AddObserver(vtkCommand::ErrorEvent, callback);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, callback);
}

/// The last line of a VTK error text, without the object prefix.
std::string shortText(const std::string& message) {
    std::string text = message;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
    const auto colon = text.rfind("): ");
    return colon == std::string::npos ? text : text.substr(colon + 3);
}

/// Compresses `src` into the gzip file `dst` at level 1 (noisy CT barely compresses better
/// at higher levels, which cost four times the time). Throws IoError.
void gzipFile(const std::string& src, const std::string& dst) {
    std::FILE* in = std::fopen(src.c_str(), "rb");
    gzFile out = in ? gzopen(dst.c_str(), "wb1") : nullptr;
    bool ok = in && out;
    std::vector<char> buffer(1 << 20);
    while (ok) {
        const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), in);
        if (n == 0)
            break;
        ok = gzwrite(out, buffer.data(), static_cast<unsigned>(n)) == static_cast<int>(n);
    }
    ok = ok && !std::ferror(in);
    if (in)
        std::fclose(in);
    if (out)
        ok = gzclose(out) == Z_OK && ok;
    if (!ok) {
        std::remove(dst.c_str());
        throw IoError("cannot write " + dst);
    }
}

bool fileExists(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

} // namespace

bool PhantomNifti::hasNiftiExtension(const std::string& path) {
    return endsWith(path, ".nii.gz") || endsWith(path, ".nii");
}

std::string PhantomNifti::stem(const std::string& path) {
    if (endsWith(path, ".nii.gz"))
        return path.substr(0, path.size() - 7);
    if (endsWith(path, ".nii"))
        return path.substr(0, path.size() - 4);
    return path;
}

void PhantomNifti::write(vtkImageData* image, const std::string& path) {
    if (!hasNiftiExtension(path))
        throw InputError("output must end in .nii or .nii.gz: " + path);
    double origin[3];
    image->GetOrigin(origin);
    // The writer takes the geometry from the matrices; the data it sees starts at 0.
    vtkNew<vtkImageData> atZero;
    atZero->ShallowCopy(image);
    atZero->SetOrigin(0, 0, 0);
    // VTK writes the plain .nii; a .nii.gz is then compressed here, at a faster level.
    const std::string tmp = temporaryPathBeside(path) + ".nii";
    vtkNew<vtkNIFTIImageWriter> writer;
    vtkNew<vtkCallbackCommand> callback;
    std::string vtkMessage;
    captureErrors(writer, callback, &vtkMessage);
    writer->SetInputData(atZero);
    writer->SetFileName(tmp.c_str());
    auto ras = rasMatrix(origin);
    writer->SetQFormMatrix(ras);
    writer->SetSFormMatrix(ras);
    writer->SetDescription("wvc phantom (LPS grid, RAS qform)");
    writer->Write();
    if (writer->GetErrorCode() != 0 || !fileExists(tmp)) {
        std::remove(tmp.c_str());
        throw IoError("cannot write " + path +
                      (vtkMessage.empty() ? std::string() : ": " + shortText(vtkMessage)));
    }
    if (extensionOf(path) == ".nii") {
        commitAtomically(tmp, path);
        return;
    }
    const std::string tmpGz = tmp + ".gz";
    try {
        gzipFile(tmp, tmpGz);
    } catch (const IoError&) {
        std::remove(tmp.c_str());
        throw IoError("cannot write " + path);
    }
    std::remove(tmp.c_str());
    commitAtomically(tmpGz, path);
}

vtkSmartPointer<vtkImageData> PhantomNifti::read(const std::string& path) {
    if (!fileExists(path))
        throw IoError("cannot read " + path + ": no such file");
    vtkNew<vtkNIFTIImageReader> reader;
    vtkNew<vtkCallbackCommand> callback;
    std::string vtkMessage;
    captureErrors(reader, callback, &vtkMessage);
    if (!reader->CanReadFile(path.c_str()))
        throw InputError("not a NIfTI file: " + path);
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* out = reader->GetOutput();
    if (reader->GetErrorCode() != 0 || !out || out->GetNumberOfPoints() == 0)
        throw IoError("cannot read " + path +
                      (vtkMessage.empty() ? std::string() : ": " + shortText(vtkMessage)));
    vtkMatrix4x4* q = reader->GetQFormMatrix();
    if (!q || !isPhantomRotation(q))
        throw InputError("not a wvc phantom volume (unexpected orientation): " + path);
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->ShallowCopy(out);
    image->SetOrigin(-q->GetElement(0, 3), -q->GetElement(1, 3), q->GetElement(2, 3));
    return image;
}

} // namespace wvc
