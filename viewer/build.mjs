// Bundles src/main.js (three.js + GLTFLoader + OrbitControls) into ONE minified IIFE at
// ../crates/drape/assets/viewer.min.js, which crates/drape/src/viewer.rs inlines into drape.html.
// Run: cd viewer && npm ci && npm run build. The output is deterministic for a given lockfile.
// `node build.mjs --check` writes nothing and fails if the committed bundle differs from a fresh
// build (crates/drape/tests/browser.rs runs it, so the bundle cannot drift from src/main.js).
import { build } from 'esbuild';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';

const three = JSON.parse(readFileSync('node_modules/three/package.json', 'utf8'));
const esbuildPkg = JSON.parse(readFileSync('node_modules/esbuild/package.json', 'utf8'));
const licence = readFileSync('node_modules/three/LICENSE', 'utf8').trim();
const out = '../crates/drape/assets/viewer.min.js';

const banner = [
  '/*!',
  ` * unseam drape viewer (viewer/src/main.js), bundled with esbuild ${esbuildPkg.version}.`,
  ` * Contains three.js ${three.version} (build/three.module.js, examples/jsm/loaders/GLTFLoader.js,`,
  ' * examples/jsm/controls/OrbitControls.js and the utils they import), under this licence:',
  ' *',
  ...licence.split('\n').map((l) => (l ? ` * ${l}` : ' *')),
  ' */',
].join('\n');

const result = await build({
  entryPoints: ['src/main.js'],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  platform: 'browser',
  legalComments: 'eof',
  banner: { js: banner },
  charset: 'utf8',
  write: false,
  logLevel: 'warning',
});
let js = result.outputFiles[0].text;
// The bundle is inlined in a <script> element: it must not end that element early or switch the
// HTML tokenizer into its escaped state.
for (const bad of ['</script', '<!--', '<script']) {
  if (js.toLowerCase().includes(bad)) {
    throw new Error(`bundle contains ${bad}; it cannot be inlined in <script>`);
  }
}
if (!js.endsWith('\n')) js += '\n';
if (process.argv.includes('--check')) {
  const committed = existsSync(out) ? readFileSync(out, 'utf8') : '';
  if (committed !== js) {
    console.error(`${out} is not the build of src/main.js: run \`cd viewer && npm run build\``);
    process.exit(1);
  }
  console.log(`${out} is up to date (${js.length} bytes)`);
  process.exit(0);
}
writeFileSync(out, js);
console.log(`${out}: ${js.length} bytes (three ${three.version}, esbuild ${esbuildPkg.version})`);
