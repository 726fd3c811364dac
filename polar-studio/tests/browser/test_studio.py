"""The studio in a real browser, through the page's data-testid hooks and input names."""

import json
import urllib.error
import urllib.request

from conftest import SYSTEM_A

SETTLED = """() => {
    const items = [...document.querySelectorAll('[data-testid=checks] > li')];
    return items.length > 5 && items.every((li) => li.dataset.status !== 'running');
}"""


def write(page, text):
    page.fill("[data-testid=spec]", text)


def verdicts(page):
    page.wait_for_function(SETTLED, timeout=60_000)
    return page.eval_on_selector_all(
        "[data-testid=checks] > li", "items => items.map(li => [li.dataset.tag, li.dataset.status])"
    )


def test_a_valid_declaration_passes_every_condition(page):
    # a failing text first, so that the verdicts read below are the valid text's own
    write(page, SYSTEM_A.replace("g1: [1, 0, 0]", "g1: [xi1 - 3, 0, 0]"))
    assert dict(verdicts(page))["a3"] == "fail"
    write(page, SYSTEM_A)
    found = dict(verdicts(page))
    for tag in ["a3", "a4", "a5", "a6", "a7"]:
        assert found.get(tag) == "pass", found
    assert set(found.values()) == {"pass"}, found
    assert "h1 = 1 / (1 + xi1^2)" in page.inner_text("[data-testid=law]")


def test_a_g11_that_changes_sign_fails_a3(page):
    write(page, SYSTEM_A.replace("g1: [1, 0, 0]", "g1: [xi1 - 3, 0, 0]"))
    found = dict(verdicts(page))
    assert found["a3"] == "fail", found


def test_a_typo_is_named_in_the_errors(page):
    write(page, SYSTEM_A.replace("tan(alpha)", "tna(alpha)"))
    page.wait_for_function("() => document.querySelector('[data-testid=errors]').innerText.includes('tna')", timeout=5_000)
    text = page.inner_text("[data-testid=errors]")
    assert "unsupported function `tna`" in text and text.startswith("spec:"), text
    assert page.locator("#backdrop mark").count() == 1


def test_moving_k1_re_simulates(page):
    write(page, SYSTEM_A)
    page.wait_for_function("() => document.querySelector('[data-testid=final-norm]').innerText !== '–'", timeout=30_000)
    # ξ(0) is set to a start in the first check region where the law is defined
    start = [float(page.input_value(f"input[name=xi0_{i}]")) for i in (1, 2, 3)]
    assert 1 <= start[0] <= 5 and 2.5 <= start[1] <= 6 and 4.5 <= start[2] <= 8, start
    before = page.inner_text("[data-testid=final-norm]")
    assert float(before) < 1e-3
    assert page.locator("[data-testid=plot] svg polyline").count() == 6
    page.fill("input[name=k1]", "6")
    page.wait_for_function(
        f"() => document.querySelector('[data-testid=final-norm]').innerText !== '{before}'", timeout=10_000
    )
    assert float(page.inner_text("[data-testid=final-norm]")) != float(before)


def test_junk_is_survived(page, studio):
    junk = ["", "{" * 5000, "\0" * 50 + SYSTEM_A, "xi1 * " * 3000, SYSTEM_A * 20]
    for text in junk:
        write(page, text)
        # each gets its mistakes back
        page.wait_for_function(
            "() => document.querySelectorAll('[data-testid=errors] > li').length > 0", timeout=10_000
        )
    for path in ["../../etc/passwd", "assets/..%2F..%2FCargo.toml", "%00", "api/derive"]:
        try:
            urllib.request.urlopen(studio["url"] + path, timeout=10)
            code = 200
        except urllib.error.HTTPError as error:
            code = error.code
        assert code in (404, 405), (path, code)
    request = urllib.request.Request(
        studio["url"] + "api/derive",
        data=json.dumps({"spec": "x" * 70_000}).encode(),
        headers={"content-type": "application/json"},
    )
    try:
        urllib.request.urlopen(request, timeout=10)
        raise AssertionError("a 70 KB body was taken")
    except urllib.error.HTTPError as error:
        assert error.code == 413
    write(page, SYSTEM_A)
    assert set(dict(verdicts(page)).values()) == {"pass"}


def test_it_listens_on_loopback(studio):
    assert studio["host"] == "127.0.0.1"
