// A headless Chromium driven through the DevTools protocol over its pipe
// (--remote-debugging-pipe: fd 3 in, fd 4 out, NUL-separated JSON): no server, no package
// beyond Node's own modules. Software WebGL (SwiftShader): no GPU needed.
"use strict";
const { spawn } = require("child_process");

class Browser {
  constructor(chromium, width, height) {
    this.proc = spawn(chromium, [
      "--headless", "--no-sandbox", "--remote-debugging-pipe", "--use-angle=swiftshader",
      "--enable-unsafe-swiftshader", "--disable-gpu-sandbox", "--no-first-run",
      "--allow-file-access-from-files", "--hide-scrollbars", "--force-device-scale-factor=1",
      `--window-size=${width},${height}`, "about:blank"
    ], { stdio: ["ignore", "ignore", "ignore", "pipe", "pipe"] });
    this.next = 1;
    this.pending = new Map();
    this.listeners = [];
    this.buffer = "";
    this.proc.stdio[4].on("data", (chunk) => this.receive(chunk));
    this.exited = new Promise((resolve) => this.proc.on("exit", resolve));
  }

  receive(chunk) {
    this.buffer += chunk.toString("utf8");
    let end;
    while ((end = this.buffer.indexOf("\0")) >= 0) {
      const msg = JSON.parse(this.buffer.slice(0, end));
      this.buffer = this.buffer.slice(end + 1);
      if (msg.id && this.pending.has(msg.id)) {
        const { resolve, reject, method } = this.pending.get(msg.id);
        this.pending.delete(msg.id);
        if (msg.error) reject(new Error(method + ": " + msg.error.message));
        else resolve(msg.result);
      } else if (msg.method) {
        this.listeners.forEach((f) => f(msg));
      }
    }
  }

  send(method, params = {}, sessionId = undefined) {
    const id = this.next++;
    const msg = { id, method, params };
    if (sessionId) msg.sessionId = sessionId;
    this.proc.stdio[3].write(JSON.stringify(msg) + "\0");
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, method });
      setTimeout(() => reject(new Error(method + ": no answer in 60 s")), 60000).unref();
    });
  }

  on(f) {
    this.listeners.push(f);
  }

  // A page (its session) with the runtime, log and page events on.
  async page(width, height) {
    const { targetId } = await this.send("Target.createTarget", { url: "about:blank" });
    const { sessionId } = await this.send("Target.attachToTarget", { targetId, flatten: true });
    const s = (method, params) => this.send(method, params, sessionId);
    await s("Page.enable");
    await s("Runtime.enable");
    await s("Log.enable");
    await s("Emulation.setDeviceMetricsOverride", { width, height, deviceScaleFactor: 1, mobile: false });
    return { sessionId, send: s };
  }

  async close() {
    try {
      await this.send("Browser.close");
    } catch (e) {
      this.proc.kill();
    }
    await this.exited;
  }
}

module.exports = { Browser };
