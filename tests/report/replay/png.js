// PNG decoding for the replay's browser test (8-bit RGB or RGBA, not interlaced: what Chromium
// and the program write), and the two images' difference over a region.
"use strict";
const zlib = require("zlib");

function paeth(a, b, c) {
  const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// {width, height, rgba: Uint8Array}
function decode(buf) {
  let pos = 8, width = 0, height = 0, type = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos), kind = buf.toString("latin1", pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (kind === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error("png: only 8-bit, not interlaced");
      type = data[9];
    } else if (kind === "IDAT") {
      idat.push(data);
    }
    pos += 12 + len;
  }
  const channels = type === 6 ? 4 : type === 2 ? 3 : 0;
  if (!channels) throw new Error("png: colour type " + type + " (RGB or RGBA only)");
  const raw = zlib.inflateSync(Buffer.concat(idat)), stride = width * channels;
  const px = new Uint8Array(height * stride);
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (stride + 1)], src = y * (stride + 1) + 1, row = y * stride;
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? px[row + x - channels] : 0, b = y > 0 ? px[row - stride + x] : 0;
      const c = x >= channels && y > 0 ? px[row - stride + x - channels] : 0;
      const v = raw[src + x];
      px[row + x] = (f === 0 ? v : f === 1 ? v + a : f === 2 ? v + b : f === 3 ? v + ((a + b) >> 1) : v + paeth(a, b, c)) & 255;
    }
  }
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; ++i) {
    for (let k = 0; k < 3; ++k) rgba[i * 4 + k] = px[i * channels + k];
    rgba[i * 4 + 3] = channels === 4 ? px[i * channels + 3] : 255;
  }
  return { width, height, rgba };
}

// Over a w x h region at (ax, ay) of a and (bx, by) of b: the mean absolute difference of the
// RGB channels (0..255) and the share of pixels whose largest channel difference exceeds `big`.
function difference(a, ax, ay, b, bx, by, w, h, big) {
  let sum = 0, over = 0;
  for (let y = 0; y < h; ++y) {
    for (let x = 0; x < w; ++x) {
      const i = ((ay + y) * a.width + ax + x) * 4, j = ((by + y) * b.width + bx + x) * 4;
      let most = 0;
      for (let k = 0; k < 3; ++k) {
        const d = Math.abs(a.rgba[i + k] - b.rgba[j + k]);
        sum += d;
        most = Math.max(most, d);
      }
      if (most > big) ++over;
    }
  }
  return { mean: sum / (3 * w * h), over: over / (w * h) };
}

module.exports = { decode, difference };
