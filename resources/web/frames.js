// A frame's image: JPEG and PNG through createImageBitmap (decoded off the main thread),
// raw and zlib RGB through ImageData. Other codecs are not decoded in the browser.

import { Codec } from './protocol.js';

async function inflate(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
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
    case Codec.jpeg: return createImageBitmap(new Blob([frame.image], { type: 'image/jpeg' }));
    case Codec.png: return createImageBitmap(new Blob([frame.image], { type: 'image/png' }));
    case Codec.raw: return rgbBitmap(frame.image, frame.width, frame.height);
    case Codec.zlib: return rgbBitmap(await inflate(frame.image), frame.width, frame.height);
    default: throw new Error(`codec ${frame.codec} is not decoded in the browser`);
  }
}
