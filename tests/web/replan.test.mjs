// A replan on the page (issues 15.6, 19.1, 19.4): with the kitchen door closed, the person reads
// why and what the robot does now, never the failed plan's last words as the end; the engineer
// opens the plan left behind; and nothing the person reads carries a PDDL name of the home.
import { test } from "node:test";
import assert from "node:assert/strict";
import { openPage, idle, startServer } from "./browser.mjs";

test("a replan is told in words and the earlier plan kept", { skip: process.env.MIDAS_WEB_SERVER === "double" }, async () => {
  const server = await startServer(0, "50", ["--fault", "door-closed=kitchen-door"]);
  const b = await openPage(server.url);
  const { page } = b;
  try {
    await idle(page);
    // The person's texts as the page shows them, sampled while the robot works.
    const seen = new Set();
    const sample = async () => {
      for (const id of ["doing", "says", "why", "confirm-text"]) seen.add(await page.textContent("#" + id));
      for (const t of await page.$$eval("#person button", (bs) => bs.map((x) => x.textContent))) seen.add(t);
    };
    await page.click('button[data-item="migralgine"]');
    await sample();
    await page.click('button[data-request="bring migralgine to the person"]');
    await sample();
    await page.click("#confirm-yes");
    // Why the plan changed stays on the page while the new plan runs.
    await page.waitForSelector("#why:not([hidden])", { timeout: 60000 });
    assert.match(await page.textContent("#why"), /^Change of plan: The kitchen door is closed; I am /);
    await sample();
    await b.shot("replan-told");
    await page.waitForFunction(() => document.body.dataset.outcome === "goal_reached", null, { timeout: 120000 });
    await sample();
    assert.doesNotMatch(await page.textContent("#says"), /did not work|failed/);
    assert.match(await page.textContent("#why"), /The kitchen door is closed; I am /);
    // The plan left behind, with why.
    await page.waitForSelector("#earlier-plans:not([hidden])");
    assert.equal((await page.$$("#plans-history > li")).length, 1);
    assert.match(await page.textContent("#plans-history"), /kitchen-door is closed/);
    await b.shot("replan-history");
    // The home's PDDL names (from the API: the world's and the plans'), but the words of the
    // item labels and of the goals offered, appear in no text for the person.
    const names = await page.evaluate(async () => {
      const w = await (await fetch("/api/world")).json();
      const plans = await (await fetch("/api/plans")).json();
      const out = new Set();
      for (const list of [w.waypoints, w.items, w.doors, w.scenes]) for (const x of list) out.add(x.name);
      for (const p of plans.plans) for (const s of p.plan.steps) { out.add(s.action); s.args.forEach((a) => out.add(a)); }
      const words = new Set();
      for (const i of w.items) for (const t of i.label.toLowerCase().split(/[^a-z0-9]+/)) words.add(t);
      // The goals' sentences are the person's words (tests/supervisor/person_words_test.cpp checks them).
      const goals = await (await fetch("/api/goals")).json();
      for (const g of goals.goals) for (const t of (g.label + " " + g.confirm).toLowerCase().split(/[^a-z0-9-]+/)) words.add(t);
      return [...out].filter((n) => !words.has(n.toLowerCase()));
    });
    assert.ok(names.includes("migralgine") && names.includes("pt5"), names.join(" "));
    for (const text of seen) {
      const tokens = text.toLowerCase().split(/[^a-z0-9_-]+/);
      for (const n of names) assert.ok(!tokens.includes(n), `"${text}" names ${n}`);
    }
    assert.deepEqual(b.problems, []);
  } finally {
    await b.close();
    await server.kill();
  }
});
