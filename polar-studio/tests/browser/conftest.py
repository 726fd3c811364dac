"""The studio served by the workspace's `polar` program, and a headless Chromium page
on it (Debian's Chromium, driven by Playwright for Python)."""

import os
import pathlib
import re
import shutil
import subprocess

import pytest
from playwright.sync_api import sync_playwright

WORKSPACE = pathlib.Path(__file__).resolve().parents[3]
SYSTEM_A = (WORKSPACE / "polar" / "specs" / "system_a.polar").read_text()


def polar_program():
    """$POLAR, else the debug build (built by cargo if needed)."""
    given = os.environ.get("POLAR")
    if given:
        return given
    subprocess.run([shutil.which("cargo"), "build", "--quiet", "-p", "polar"], cwd=WORKSPACE, check=True)
    return str(WORKSPACE / "target" / "debug" / "polar")


@pytest.fixture(scope="session")
def studio():
    """The server's URL, printed by `polar studio` on its first line."""
    server = subprocess.Popen(
        [polar_program(), "studio", "--port", "18765"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    line = server.stdout.readline()
    match = re.search(r"http://([\d.]+):(\d+)/", line)
    assert match, line
    yield {"url": match.group(0), "host": match.group(1)}
    server.terminate()
    server.wait(timeout=10)


@pytest.fixture(scope="session")
def browser():
    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=os.environ.get("CHROMIUM", "/usr/bin/chromium"))
        yield chromium
        chromium.close()


@pytest.fixture
def page(browser, studio):
    page = browser.new_page()
    page.goto(studio["url"])
    yield page
    page.close()
