// Loads the WebAssembly build for the node tests: from WISE_WEB (default build/web), with the
// .wasm read from disk, as a browser would fetch it.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const webDir = path.resolve(root, process.env.WISE_WEB || 'build/web');

export async function load() {
  const js = path.join(webDir, 'js');
  const mod = await import(path.join(js, 'wise.mjs'));
  const wise = await mod.loadWise({ wasmBinary: fs.readFileSync(path.join(js, 'libwise.wasm')) });
  return { wise, mod };
}
