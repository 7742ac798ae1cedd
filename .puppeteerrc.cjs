// Use the system Chromium when one is installed (CI, offline machines); otherwise let
// puppeteer download its own browser as usual.
const fs = require('fs');
const candidates = [
  process.env.PUPPETEER_EXECUTABLE_PATH,
  '/usr/lib/chromium/chromium',
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/usr/bin/google-chrome',
].filter(Boolean);
const found = candidates.find((p) => { try { fs.accessSync(p, fs.constants.X_OK); return true; } catch { return false; } });
module.exports = found ? { skipDownload: true, executablePath: found } : {};
