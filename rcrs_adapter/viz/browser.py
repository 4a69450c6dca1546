"""Driving the replay in a headless Chromium: screenshots for documents and
frame-time measurements. Needs selenium (the ``dev`` extra) and Debian's
``chromium`` and ``chromium-driver``; nothing here downloads a browser.

The flags are the ones this kind of machine needs (no GPU, no sandbox as root,
no background networking: a closed network refuses those connections) and a
fresh, empty profile per start.
"""

from __future__ import annotations

import contextlib
import shutil
import tempfile
from collections.abc import Iterator
from os import PathLike
from pathlib import Path
from typing import Any

__all__ = ["CHROMIUM_FLAGS", "BrowserError", "chromium", "open_replay", "screenshot_replay", "frame_time_ms"]

CHROMIUM_FLAGS = (
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--force-device-scale-factor=1",
)  # fmt: skip


class BrowserError(RuntimeError):
    """No Chromium, chromedriver or selenium here, or the page failed."""


@contextlib.contextmanager
def chromium(width: int = 1400, height: int = 900) -> Iterator[Any]:
    """A selenium WebDriver on headless Debian Chromium, quit on exit."""
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        raise BrowserError("selenium is not installed (pip install selenium)") from None
    binary, driver_path = shutil.which("chromium"), shutil.which("chromedriver")
    if binary is None or driver_path is None:
        raise BrowserError("chromium and chromedriver are needed (apt-get install chromium chromium-driver)")
    options = webdriver.ChromeOptions()
    options.binary_location = binary
    for flag in (*CHROMIUM_FLAGS, f"--window-size={width},{height}"):
        options.add_argument(flag)
    with tempfile.TemporaryDirectory(prefix="chromium-profile-") as profile:
        options.add_argument(f"--user-data-dir={profile}")
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        from selenium.common.exceptions import WebDriverException

        try:
            driver = webdriver.Chrome(service=Service(driver_path), options=options)
        except WebDriverException as err:
            raise BrowserError(f"chromium did not start: {err.msg}") from None
        try:
            yield driver
        finally:
            driver.quit()


def open_replay(driver: Any, html: str | PathLike[str]) -> None:
    """Load a replay file; raise :class:`BrowserError` when its script failed."""
    driver.get(Path(html).resolve().as_uri())
    if driver.execute_script("return typeof window.replay") != "object":
        raise BrowserError(f"{html}: the viewer did not start")
    errors = driver.execute_script("return window.replay.errors")
    if errors:
        raise BrowserError(f"{html}: script errors: {errors}")


def screenshot_replay(html: str | PathLike[str], out: str | PathLike[str], *, cycle: int | None = None,
                      select: int | None = None, size: tuple[int, int] = (1400, 900)) -> Path:
    """A PNG of the replay at ``cycle`` (default: the last) with human ``select``
    clicked (its state and schedule in the side panel)."""
    with chromium(*size) as driver:
        open_replay(driver, html)
        driver.execute_script(
            "const r = window.replay; r.seek(arguments[0] === null ? r.cycles : arguments[0]);"
            "r.select(arguments[1]); r.render();", cycle, select)
        driver.save_screenshot(str(out))
    return Path(out)


def frame_time_ms(html: str | PathLike[str], *, frames: int = 100, repeats: int = 3) -> list[float]:
    """Mean milliseconds per drawn frame (stepping through the run), per repeat."""
    with chromium() as driver:
        open_replay(driver, html)
        return [float(driver.execute_script("return window.replay.benchmark(arguments[0])", frames))
                for _ in range(repeats)]
