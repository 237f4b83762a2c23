// The replay viewer in a real headless browser (Debian's chromium, driven by puppeteer-core from
// tools/viewer/node_modules): records two metaworld/pick-place episodes with `lwm run --record`,
// writes their page with `lwm view`, opens it from disk and checks what it draws.
//   node tests/viewer/browser_test.mjs --lwm build/bin/lwm --work DIR [--screenshot FILE.png]
// Exits 77 (ctest's SKIP_RETURN_CODE) when chromium is not installed.
import { execFileSync } from "node:child_process";
import { existsSync, mkdirSync, readFileSync, rmSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const args = {};
for (let i = 2; i + 1 < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, "")] = process.argv[i + 1];
const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const chromium = ["/usr/bin/chromium", "/usr/bin/chromium-browser"].find((p) => existsSync(p));
if (!chromium) {
  console.log("SKIP: chromium is not installed (tools/install-deps installs Debian's chromium)");
  process.exit(77);
}
const require = createRequire(path.join(repo, "tools/viewer/package.json"));
let puppeteer;
try {
  puppeteer = require("puppeteer-core");
} catch {
  console.error("puppeteer-core is missing from tools/viewer/node_modules: run tools/install-deps");
  process.exit(1);
}

let passed = 0, failed = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (ok) ++passed; else ++failed;
}

const work = path.resolve(args.work || "viewer-test");
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
const run = path.join(work, "run");
const lwm = path.resolve(args.lwm);
execFileSync(lwm, ["run", "--task", "metaworld/pick-place", "--pipeline", "lwm", "--episodes", "2", "--record",
                   "--quiet", "--out", run], { stdio: ["ignore", "ignore", "inherit"] });
execFileSync(lwm, ["view", run], { stdio: ["ignore", "ignore", "inherit"] });
const result = JSON.parse(readFileSync(path.join(run, "result.json"), "utf8"));

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1100,700"],
  defaultViewport: { width: 1100, height: 700 },
});
try {
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(pathToFileURL(path.join(run, "view.html")).href);
  await page.waitForSelector("body[data-ready='1']", { timeout: 30000 });
  check(errors.length === 0, `the page runs without errors ${errors.join("; ")}`);

  const rows = await page.$$eval("#episodes tbody tr", (trs) => trs.map((tr) => tr.children[0].textContent));
  const episodes = result.episodes.map((e) => `episode ${e.index}`);
  check(episodes.every((e) => rows.includes(e)), `the episode table lists the run's episodes (${rows.join(", ")})`);

  // Pixels of the canvas whose chromaticity is that of a role's colour (shading changes the
  // brightness, not the hue): a mask per role.
  const masks = () => page.evaluate(() => {
    const c = document.querySelector("#canvas canvas");
    const t = document.createElement("canvas");
    t.width = c.width; t.height = c.height;
    const g = t.getContext("2d");
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, t.width, t.height).data;
    const h = window.lwmViewer.replays[window.lwmViewer.episode].header;
    const colour = (role) => h.bodies.find((b) => b.role === role).rgba;
    const out = {};
    for (const role of ["robot", "object"]) {
      const [r, gg, b] = colour(role);
      const s = r + gg + b;
      const mask = new Uint8Array(t.width * t.height);
      let n = 0;
      for (let i = 0; i < mask.length; ++i) {
        const pr = px[4 * i], pg = px[4 * i + 1], pb = px[4 * i + 2], ps = pr + pg + pb;
        if (ps < 60) continue;
        if (Math.abs(pr / ps - r / s) < 0.05 && Math.abs(pg / ps - gg / s) < 0.05 && Math.abs(pb / ps - b / s) < 0.05) {
          mask[i] = 1; ++n;
        }
      }
      out[role] = { n, mask: Array.from(mask) };
    }
    return out;
  });

  const before = await masks();
  check(before.robot.n > 200, `the robot's colour appears (${before.robot.n} pixels)`);
  check(before.object.n > 20, `the object's colour appears (${before.object.n} pixels)`);

  // The step where the hand is farthest from where it started, set through the scrubber.
  const far = await page.evaluate(() => {
    const r = window.lwmViewer.replays[window.lwmViewer.episode];
    let best = 0, d = 0;
    for (let k = 0; k < r.frames; ++k) {
      const e = Math.hypot(r.ee[3 * k] - r.ee[0], r.ee[3 * k + 1] - r.ee[1], r.ee[3 * k + 2] - r.ee[2]);
      if (e > d) { d = e; best = k; }
    }
    return best;
  });
  await page.$eval("#scrubber", (el, v) => { el.value = String(v); el.dispatchEvent(new Event("input")); }, far);
  check(await page.evaluate(() => window.lwmViewer.step) === far, `the scrubber moves the replay to step ${far}`);
  const after = await masks();
  let changed = 0;
  for (let i = 0; i < after.robot.mask.length; ++i) if (after.robot.mask[i] !== before.robot.mask[i]) ++changed;
  check(changed > 200, `moving the scrubber changes the picture where the arm is (${changed} pixels)`);
  if (args.screenshot) await page.screenshot({ path: args.screenshot });

  const second = await page.$$("#episodes tbody tr");
  await second[1].click();
  check(await page.evaluate(() => window.lwmViewer.episode) === 1, "clicking a row loads that episode");
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
