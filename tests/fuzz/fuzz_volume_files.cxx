// libFuzzer target for the scan readers of NIfTI, MetaImage, NRRD and VTI files
// (study/src/VolumeFileReader, VolumeFileHeader): the first byte picks the format, the rest
// is the file. Reading must end in a volume or a wvc::Error, never a crash, a hang or an
// allocation past the limits. WVC_FUZZ_WRITE_SEEDS=DIR writes the seed corpus and exits.
#include "FuzzScratch.h"

#include "VolumeFileReader.h"
#include "VolumeReaderMessages.h"

#include "wvc/core/Error.h"

#include <vtkImageData.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <cstring>

using wvc::VolumeFileReader;

namespace {

struct Kind {
    const char* extension;
    VolumeFileReader::Format format;
};
const Kind kKinds[] = {{".mha", VolumeFileReader::Format::MetaImage},
                       {".nrrd", VolumeFileReader::Format::Nrrd},
                       {".nii", VolumeFileReader::Format::Nifti},
                       {".vti", VolumeFileReader::Format::Vti}};

vtkNew<vtkImageData> smallCt() {
    vtkNew<vtkImageData> image;
    image->SetDimensions(8, 6, 5);
    image->SetSpacing(0.7, 0.7, 2.0);
    image->AllocateScalars(VTK_SHORT, 1);
    auto* v = static_cast<short*>(image->GetScalarPointer());
    for (int i = 0; i < 8 * 6 * 5; ++i)
        v[i] = static_cast<short>(i % 3 == 0 ? -1000 : 40);
    return image;
}

void writeSeeds(const std::string& out) {
    using wvc::fuzz::writeSeed;
    std::filesystem::create_directories(out);
    const std::string tmp = wvc::fuzz::scratchFolder("fuzz-volume-seeds");
    vtkNew<vtkImageData> ct = smallCt();
    vtkNew<vtkMetaImageWriter> mha;
    mha->SetInputData(ct);
    mha->SetCompression(false);
    mha->SetFileName((tmp + "/a.mha").c_str());
    mha->Write();
    writeSeed(out, "seed-metaimage", 0, tmp + "/a.mha");
    mha->SetCompression(true);
    mha->SetFileName((tmp + "/b.mha").c_str());
    mha->Write();
    writeSeed(out, "seed-metaimage-zlib", 0, tmp + "/b.mha");
    {
        std::ofstream nrrd(tmp + "/a.nrrd", std::ios::binary);
        nrrd << "NRRD0004\ntype: short\ndimension: 3\nsizes: 8 6 5\nencoding: raw\n"
                "endian: little\nspace: left-posterior-superior\n"
                "space directions: (0.7,0,0) (0,0.7,0) (0,0,2)\nspace origin: (1,2,3)\n\n";
        nrrd.write(static_cast<const char*>(ct->GetScalarPointer()), 8 * 6 * 5 * 2);
    }
    writeSeed(out, "seed-nrrd", 1, tmp + "/a.nrrd");
    vtkNew<vtkNIFTIImageWriter> nii;
    nii->SetInputData(ct);
    nii->SetFileName((tmp + "/a.nii").c_str());
    nii->Write();
    writeSeed(out, "seed-nifti", 2, tmp + "/a.nii");
    nii->SetFileName((tmp + "/b.nii.gz").c_str());
    nii->Write();
    writeSeed(out, "seed-nifti-gzip", 2, tmp + "/b.nii.gz");
    vtkNew<vtkXMLImageDataWriter> vti;
    vti->SetInputData(ct);
    vti->SetFileName((tmp + "/a.vti").c_str());
    vti->SetDataModeToAppended();
    vti->EncodeAppendedDataOff();
    vti->SetCompressorTypeToNone();
    vti->Write();
    writeSeed(out, "seed-vti-raw", 3, tmp + "/a.vti");
    vti->SetDataModeToAscii();
    vti->SetFileName((tmp + "/b.vti").c_str());
    vti->Write();
    writeSeed(out, "seed-vti-ascii", 3, tmp + "/b.vti");
    vti->SetDataModeToAppended();
    vti->SetCompressorTypeToLZ4();
    vti->SetFileName((tmp + "/c.vti").c_str());
    vti->Write();
    writeSeed(out, "seed-vti-lz4", 3, tmp + "/c.vti");
    std::filesystem::remove_all(tmp);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    if (const char* out = std::getenv("WVC_FUZZ_WRITE_SEEDS")) {
        writeSeeds(out);
        std::exit(0);
    }
    wvc::fuzz::quietReadersLoudReports();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1)
        return 0;
    const Kind& kind = kKinds[data[0] % 4];
    const std::string path = wvc::fuzz::scratchFolder("fuzz-volume") + "/input" + kind.extension;
    wvc::fuzz::writeBytes(path, data + 1, size - 1);
    try {
        wvc::VolumeReaderMessages messages;
        const wvc::LoadedVolume v = VolumeFileReader(path, kind.format, messages).read({});
        int dims[3];
        v.ct->GetDimensions(dims);
        if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 || v.ct->GetScalarType() != VTK_SHORT)
            std::abort(); // a volume handed on must be a usable CT
    } catch (const wvc::Error&) {
    }
    return 0;
}
