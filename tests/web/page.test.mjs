// The page in a real browser: the person's goal by keyboard only, the run to its end, the
// emergency stop, a bad goal.
import { test } from "node:test";
import assert from "node:assert/strict";
import { openPage, idle, tabTo } from "./browser.mjs";

const GOAL = "bring migralgine to the person";

test("bring migralgine to me, by keyboard only, and watch it done", async () => {
  const b = await openPage();
  const { page } = b;
  try {
    await idle(page);
    await b.shot("01-start");
    // The book is drawn where it lies, deep on the shelf (0.95 m ahead of pt6), not on pt6: its
    // distance from pt6 on the map, against pt6's from pt5, is the world's ratio.
    const ratio = await page.evaluate(async () => {
      const world = await (await fetch("/api/world")).json();
      const model = world.world || world;
      const names = model.waypoints.map((w) => w.name);
      const circles = [...document.querySelectorAll("#map circle.waypoint")];
      const at = (e, x, y) => ({ x: Number(e.getAttribute(x)), y: Number(e.getAttribute(y)) });
      const pt6 = at(circles[names.indexOf("pt6")], "cx", "cy");
      const pt5 = at(circles[names.indexOf("pt5")], "cx", "cy");
      const book = at(document.querySelector('#map text.item[data-item="book"]'), "x", "y");
      const m = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);
      const w6 = model.waypoints[names.indexOf("pt6")], w5 = model.waypoints[names.indexOf("pt5")];
      return { drawn: m(book, pt6) / m(pt6, pt5), world: 0.95 / Math.hypot(w6.x - w5.x, w6.y - w5.y) };
    });
    assert.ok(Math.abs(ratio.drawn - ratio.world) < 0.02, JSON.stringify(ratio));
    // The emergency stop comes first in the Tab order.
    await page.keyboard.press("Tab");
    assert.equal(await page.evaluate(() => document.activeElement.id), "stop");

    await tabTo(page, 'button[data-item="migralgine"]');
    await b.shot("02-what-focused");
    await page.keyboard.press("Enter");
    await page.waitForSelector("#step-where:not([hidden])");
    await tabTo(page, `button[data-request="${GOAL}"]`);
    assert.match(await page.evaluate(() => document.activeElement.textContent), /to me/);
    await b.shot("03-where");
    await page.keyboard.press("Enter");
    await page.waitForSelector("#step-confirm:not([hidden])");
    assert.match(await page.textContent("#confirm-text"), /migraine tablets/);
    // The focus is on "Yes, do it".
    assert.equal(await page.evaluate(() => document.activeElement.id), "confirm-yes");
    await b.shot("04-confirm");
    await page.keyboard.press("Enter");

    // The states advance: a drive is current at some point, then the final state.
    await page.waitForSelector('#automaton g.state.current[data-state^="move-mobile-base"]', { timeout: 60000 });
    await b.shot("05-driving");
    await page.waitForSelector('#automaton g.state.current[data-state="PlanCompleted"]', { timeout: 120000 });
    await page.waitForFunction(() => document.body.dataset.outcome === "goal_reached");
    // Every state of the plan was entered.
    const notEntered = await page.$$eval("#automaton g.state.normal:not(.done):not(.current), #automaton g.state.initial:not(.done)",
      (gs) => gs.map((g) => g.dataset.state));
    assert.deepEqual(notEntered, []);
    // The map shows the robot arrived with the person.
    await page.waitForSelector('#map-robot[data-waypoint="pt5"]');
    assert.match(await page.textContent("#map-caption"), /at pt5.*with the person/);
    assert.match(await page.textContent("#doing"), /goal is reached/i);
    assert.ok((await page.$$("#plan tbody tr")).length >= 10);
    assert.ok((await page.$$("#trace li")).length > 15);
    await b.shot("06-done");
    assert.deepEqual(b.problems, []);
  } finally {
    await b.close();
  }
});

test("the emergency stop, pressed during a run, stops the robot", async () => {
  const b = await openPage();
  const { page } = b;
  try {
    await idle(page);
    await page.click('button[data-item="migralgine"]');
    await page.click(`button[data-request="${GOAL}"]`);
    await page.click("#confirm-yes");
    await page.waitForSelector('#automaton g.state.current[data-state^="move-mobile-base"]', { timeout: 60000 });
    await b.shot("07-before-stop");
    await page.keyboard.press("Escape");  // one key, wherever the focus is
    await page.waitForFunction(() => document.body.dataset.outcome === "stopped", null, { timeout: 30000 });
    await page.waitForSelector('#automaton g.state.current[data-state="PlanFailed"]');
    assert.match(await page.textContent("#doing"), /emergency stop/i);
    // The robot stood still short of the person, and stays there.
    const robot = async () => page.$eval("#map-robot", (g) => [g.dataset.waypoint, g.querySelector("circle").getAttribute("cx")]);
    const [where, x] = await robot();
    assert.notEqual(where, "pt5");
    await page.waitForTimeout(1000);
    assert.deepEqual(await robot(), [where, x]);
    await b.shot("08-stopped");
    assert.deepEqual(b.problems, []);
  } finally {
    await b.close();
  }
});

test("a bad goal is refused with the reason on the page", async () => {
  const b = await openPage();
  const { page } = b;
  try {
    await idle(page);
    await page.click("#free-goal summary");
    await page.fill("#goal-input", "bring unicorn to the person");
    await page.keyboard.press("Enter");
    await page.waitForSelector("#goal-error:not([hidden])");
    const text = await page.textContent("#goal-error");
    assert.match(text, /unicorn/);
    assert.equal(await page.getAttribute("#goal-error", "role"), "alert");
    assert.ok(await page.isHidden("#did-you-mean"));
    await b.shot("09-bad-goal");
    // A typo is asked back, with what it may have meant to press.
    await page.fill("#goal-input", "brnig the book");
    await page.keyboard.press("Enter");
    await page.waitForSelector('#did-you-mean:not([hidden]) button[data-meaning="bring the book"]');
    assert.equal(await page.textContent("#goal-error"), "Did you mean 'bring the book'?");
    await b.shot("09b-did-you-mean");
    await page.click('#did-you-mean button[data-meaning="bring the book"]');
    await page.waitForFunction(() => document.body.dataset.phase === "running" || document.body.dataset.phase === "planning");
    assert.ok(await page.isHidden("#did-you-mean"));
    assert.ok(await page.isHidden("#goal-error"));
    await page.keyboard.press("Escape");  // the next test starts its own mission
    await page.waitForFunction(() => document.body.dataset.outcome === "stopped", null, { timeout: 30000 });
  } finally {
    await b.close();
  }
});
