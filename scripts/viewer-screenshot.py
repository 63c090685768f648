"""A screenshot of the live view of a scenario, taken by headless Chromium
(the pictures of docs/viewer.md):

    python scripts/viewer-screenshot.py examples/talos_balance.yaml --at 3.0 --out docs/media/viewer_talos.png
"""

import argparse
import threading
import time

from playwright.sync_api import sync_playwright

from orca.scenario import Scenario
from orca.viewer import Viewer

FLAGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist", "--no-sandbox",
         "--disable-dev-shm-usage"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("--at", type=float, default=2.0, help="the scenario time of the picture (s)")
    parser.add_argument("--out", required=True, help="the PNG to write")
    parser.add_argument("--port", type=int, default=8130)
    parser.add_argument("--width", type=int, default=1200)
    parser.add_argument("--height", type=int, default=800)
    args = parser.parse_args()

    scenario = Scenario.from_file(args.scenario)
    viewer = Viewer(scenario.controller, port=args.port, speed=1.0)
    run = threading.Thread(target=scenario.run, kwargs={"viewer": viewer}, daemon=True)
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path="/usr/bin/chromium", headless=True, args=FLAGS)
        page = browser.new_page(viewport={"width": args.width, "height": args.height})
        page.goto(viewer.url)
        page.wait_for_selector("canvas", timeout=60000)
        while not viewer.server.get_clients():
            time.sleep(0.1)
        run.start()
        while viewer.time_field.value and float(viewer.time_field.value) < args.at and run.is_alive():
            time.sleep(0.05)
        viewer.pause()  # the software renderer then catches up
        for close in page.locator(".mantine-Notification-closeButton").all():
            close.click()  # the notice that WebGL runs in software
        time.sleep(4.0)
        page.screenshot(path=args.out, timeout=120000)
        browser.close()
    viewer.restart()  # ends the run
    run.join(timeout=30)
    viewer.close()
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
