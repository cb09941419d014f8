// A frame's image: JPEG and PNG decoded by the browser off the main thread into an
// ImageBitmap (createImageBitmap), raw and zlib RGB through ImageData. Where WebCodecs'
// ImageDecoder is there it reads the payload's bytes in place; createImageBitmap(Blob)
// would first copy them into the browser process's blob store and back, two more process
// hops per frame. Other codecs are not decoded in the browser.

import { Codec } from './protocol.js';

import { inflate } from './inflate.js';

const kMimeTypes = { [Codec.jpeg]: 'image/jpeg', [Codec.png]: 'image/png' };

async function decodeCompressed(bytes, type) {
  if (typeof ImageDecoder === 'undefined')
    return createImageBitmap(new Blob([bytes], { type }));
  const decoder = new ImageDecoder({ data: bytes, type });
  try {
    const { image } = await decoder.decode();
    try {
      return await createImageBitmap(image);
    } finally {
      image.close();
    }
  } finally {
    decoder.close();
  }
}

function rgbBitmap(rgb, width, height) {
  if (rgb.length !== width * height * 3) throw new Error('raw image of the wrong size');
  const rgba = new Uint8ClampedArray(width * height * 4);
  for (let i = 0, o = 0; i < rgb.length; i += 3, o += 4) {
    rgba[o] = rgb[i];
    rgba[o + 1] = rgb[i + 1];
    rgba[o + 2] = rgb[i + 2];
    rgba[o + 3] = 255;
  }
  return createImageBitmap(new ImageData(rgba, width, height));
}

/** Whether the page decodes frames of this codec. */
export function decodable(codec) {
  return codec === Codec.jpeg || codec === Codec.png || codec === Codec.raw ||
    codec === Codec.zlib;
}

/** The frame's image as an ImageBitmap. */
export async function decodeImage(frame) {
  switch (frame.codec) {
    case Codec.jpeg:
    case Codec.png: return decodeCompressed(frame.image, kMimeTypes[frame.codec]);
    case Codec.raw: return rgbBitmap(frame.image, frame.width, frame.height);
    case Codec.zlib: return rgbBitmap(await inflate(frame.image), frame.width, frame.height);
    default: throw new Error(`codec ${frame.codec} is not decoded in the browser`);
  }
}
