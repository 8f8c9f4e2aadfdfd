"""Opens a page of `snakesweep report` in headless Chromium (Debian's chromium and
chromium-driver, driven by python3-selenium) from disk, checks that it renders without a
script error, clicks the diagram cell of one run and checks that the run panel then shows
that run: its title, its label, its omega(t), spectrum and ground-trace charts with drawn
lines. With --members M the diagram is an ensemble's: the cell holding the run is clicked
first and must list M members and the shares with their intervals, then the member is
clicked. The legend must list the labels in physical order; the address #run=N (no leading
zeros) must open the run, and a run the file does not have must be said to be missing.
Saves a screenshot and prints its number of distinct colours. Exit status 0 if every
check passed, 1 if one failed (it says which), 2 for bad arguments."""
import argparse
import os
import re
import sys
import tempfile

from selenium import webdriver
from selenium.common.exceptions import TimeoutException
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.support import expected_conditions as EC
from selenium.webdriver.support.ui import WebDriverWait


PHYSICAL = ["stationary", "oscillating", "straight", "meandering", "irregular", "chaotic", "diverged", "error"]


def browser(user_dir):
    o = webdriver.ChromeOptions()
    o.binary_location = "/usr/bin/chromium"
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--window-size=1400,1200", "--user-data-dir=" + user_dir):
        o.add_argument(flag)
    o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        sys.exit(1)


TIMEOUT = [15.0]  # s a condition is waited for (--timeout)


def wait_for(d, condition, what):
    """Waits up to TIMEOUT s for `condition`; a timeout is a failed check that shows the run panel."""
    try:
        WebDriverWait(d, TIMEOUT[0]).until(condition)
    except TimeoutException:
        panel = d.find_element(By.ID, "run-panel").text.replace("\n", " | ")[:300]
        check(False, f"{what} (the run panel shows: {panel})")


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("dir", help="the report's directory")
    p.add_argument("--run", required=True, help="run id whose cell is clicked")
    p.add_argument("--label", help="the label the run panel must show")
    p.add_argument("--cells", type=int, help="the number of cells the diagram must have")
    p.add_argument("--members", type=int, help="an ensemble: the members the run's cell must list")
    p.add_argument("--screenshot", required=True, help="PNG to write")
    p.add_argument("--timeout", type=float, default=15.0,
                   help="seconds each condition is waited for (default 15; a check meant to fail needs less)")
    a = p.parse_args()
    TIMEOUT[0] = a.timeout
    index = os.path.abspath(os.path.join(a.dir, "index.html"))
    if not os.path.exists(index):
        sys.stderr.write(f"report_in_browser: no {index}\n")
        sys.exit(2)
    with tempfile.TemporaryDirectory() as user_dir:
        d = browser(user_dir)
        try:
            d.get("file://" + index)
            wait_for(d, EC.presence_of_element_located((By.ID, "diagram-svg")), "the page draws the diagram")
            cells = d.find_elements(By.CSS_SELECTOR, "#diagram-svg rect.cell")
            check(len(cells) > 0 and (a.cells is None or len(cells) == a.cells),
                  f"the diagram has {len(cells)} cells" + (f" (want {a.cells})" if a.cells else ""))
            legend = d.find_element(By.ID, "legend").text
            check(legend.strip() != "", "the legend: " + legend)
            named = [n for n in re.findall(r"[a-z]+", legend) if n in PHYSICAL]
            check(named == sorted(named, key=PHYSICAL.index), "the legend in physical order: " + " ".join(named))
            if a.members:
                cell = next((c for c in d.find_elements(By.CSS_SELECTOR, "#diagram-svg rect.cell.ensemble")
                             if a.run in (c.get_attribute("data-runs") or "").split(",")), None)
                check(cell is not None, f"an ensemble cell holds run {a.run}")
                cell.click()
                wait_for(d, EC.presence_of_element_located((By.ID, "cell-members")), "the cell lists its members")
                members = d.find_elements(By.CSS_SELECTOR, "#cell-members tr.member")
                check(len(members) == a.members, f"the cell lists {len(members)} members (want {a.members})")
                shares = d.execute_script("return document.getElementById('cell-shares').innerText;")
                check("Wilson" in shares and "%" in shares, "the cell shows the shares: " + shares.replace("\n", " | "))
                marked = cell  # the diagram's cell stays marked while its member is shown
                d.find_element(By.CSS_SELECTOR, f'#cell-members tr.member[data-run="{a.run}"]').click()
            else:
                cell = marked = d.find_element(By.CSS_SELECTOR, f'#diagram-svg rect.cell[data-run="{a.run}"]')
                cell.click()
            wait_for(d, EC.text_to_be_present_in_element((By.ID, "run-title"), a.run), f"the panel names run {a.run}")
            wait_for(d, EC.presence_of_element_located((By.ID, "parameters")), f"the panel shows run {a.run}")
            title = d.find_element(By.ID, "run-title").text
            check(a.run in title, f"clicking the cell of run {a.run} shows '{title}'")
            if a.label:
                check(d.find_element(By.ID, "run-label").text == a.label, f"the run's label is {a.label}")
                check(a.label in d.find_element(By.ID, "evidence").text, "the evidence table names the label")
            for chart in ("omega-chart", "spectrum-chart", "trace-chart"):
                lines = d.find_elements(By.CSS_SELECTOR, f"#{chart} polyline.series")
                points = max([len(l.get_attribute("points").split()) for l in lines] or [0])
                check(points > 10, f"{chart}: {len(lines)} lines, the longest of {points} points")
            check(len(d.find_elements(By.CSS_SELECTOR, "#trace-chart circle.car")) > 0, "the trace draws the cars")
            check("selected" in marked.get_attribute("class"), "the clicked cell is marked")
            check(d.current_url.endswith("#run=" + a.run), "the address names the run: " + d.current_url)
            errors = [e["message"] for e in d.get_log("browser") if e["level"] == "SEVERE"]
            check(not errors, "no script error" + ("".join("\n      " + e for e in errors)))
            d.save_screenshot(a.screenshot)
            d.get("file://" + index + "#run=" + str(int(a.run)))
            d.refresh()
            wait_for(d, EC.presence_of_element_located((By.ID, "parameters")), f"the address #run={int(a.run)} opens the run")
            check(a.run in d.find_element(By.ID, "run-title").text, f"#run={int(a.run)} shows run {a.run}")
            d.get("file://" + index + "#run=987654")
            d.refresh()
            wait_for(d, EC.presence_of_element_located((By.ID, "run-missing")), "a run not in the file is said to be missing")
            check(d.find_element(By.ID, "run-missing").text == "There is no run 987654 in this file.",
                  "#run=987654: " + d.find_element(By.ID, "run-missing").text)
        finally:
            d.quit()
    from PIL import Image
    img = Image.open(a.screenshot).convert("RGB")
    n = len(set(img.getdata()))
    print(f"report_in_browser: {a.screenshot}: {n} distinct colours")
    check(n > 50, "the screenshot is not blank")


if __name__ == "__main__":
    main()
