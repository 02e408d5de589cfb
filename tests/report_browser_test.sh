#!/usr/bin/env bash
# The HTML report in a real browser (docs/store.md §7): writes the hand-made store of
# tests/report_store.hpp, runs `offrisk report` on it, opens the report in headless
# Chromium and reads the DOM Chromium dumps once the page has settled.
#
#   report_browser_test.sh OFFRISK MAKE_STORE WORKDIR charts|hostile|compare
#
# charts:  every chart container holds an <svg> drawn by vega-embed and is marked
#          data-rendered; the page's own error list (#report-problems: uncaught errors,
#          console.error/warn, CSP violations) is empty; Chromium logged no console
#          message; P is the value worked out on paper (7.5e-4).
# hostile: the store's campaign and vessel are named with markup that would run script;
#          the names show as text (escaped in the dumped DOM, also inside a chart's SVG
#          title) and nothing of them ran: no extra <script>, no data-pwned mark.
# compare: `offrisk compare` of two such stores (the second hostile), labelled with markup
#          that would run script and with a spec token (@ROWS@): its three charts drawn, no
#          error, the labels shown as text and nothing of them ran.
# sampled: MAKE_STORE is a sampled campaign file instead (tests/data/small_sampled_campaign.toml):
#          `offrisk run` makes its store, and the report's Monte Carlo histogram with its
#          error bars (chart-monte-carlo-histogram) is drawn beside every other chart, with
#          no error.
# Exit 77 (ctest's SKIP_RETURN_CODE) only when chromium is not installed.
set -euo pipefail
offrisk=$1 make_store=$2 work=$3 mode=$4
command -v chromium >/dev/null 2>&1 || { echo "SKIP: chromium is not installed (tools/setup-debian.sh installs it)"; exit 77; }

rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL ($mode): $*" >&2; exit 1; }
source "$(dirname "$0")/browser_page.sh"

if [[ $mode == sampled ]]; then
  "$offrisk" run "$make_store" --db "$work/store.db" --threads 2 >"$work/run.out" || fail "offrisk run failed"
elif [[ $mode == hostile ]]; then "$make_store" "$work/store.db" --hostile; else "$make_store" "$work/store.db"; fi
if [[ $mode == compare ]]; then
  "$make_store" "$work/store2.db" --hostile
  label1='baseline @ROWS@ <img src=x onerror="document.documentElement.setAttribute(&quot;data-pwned&quot;,&quot;img&quot;)">'
  label2='<script>alert(1)</script>'
  "$offrisk" compare "$work/store.db" "$work/store2.db" --label "$label1" --label "$label2" \
    --html "$work/report.html" >"$work/report.out"
else
  "$offrisk" report "$work/store.db" --html "$work/report.html" >"$work/report.out"
fi

open_page "$work/report.html" "$work"

if [[ $mode == charts ]]; then
  for id in chart-histogram chart-plan chart-plan-zoom chart-trace-engine chart-trace-telegraph chart-trace-rudder \
            chart-trace-tug-force chart-trace-tug-direction chart-trace-hawser chart-trace-distance \
            chart-contributions chart-tornado chart-exceedance chart-rounds; do
    # the container, marked drawn, with an <svg> first inside it
    grep -qE "id=\"$id\"[^>]*data-rendered=\"true\"[^>]*>(<[^>]*>)*<svg" "$dom" || fail "chart $id was not drawn"
  done
  grep -q '<td class="num">0.00075</td>' "$dom" || fail "P is not 7.5e-4 per approach"
elif [[ $mode == sampled ]]; then
  for id in chart-histogram chart-contributions chart-tornado chart-rounds chart-monte-carlo-histogram; do
    grep -qE "id=\"$id\"[^>]*data-rendered=\"true\"[^>]*>(<[^>]*>)*<svg" "$dom" || fail "chart $id was not drawn"
  done
  grep -q '<h2 id="monte-carlo">Monte Carlo inside the cells</h2>' "$dom" || fail "no Monte Carlo section"
elif [[ $mode == compare ]]; then
  for id in chart-compare-probability chart-compare-contributions chart-compare-histogram; do
    grep -qE "id=\"$id\"[^>]*data-rendered=\"true\"[^>]*>(<[^>]*>)*<svg" "$dom" || fail "chart $id was not drawn"
  done
  ! grep -q 'data-pwned="' "$dom" || fail "script from a hostile label ran (data-pwned set)"
  [[ $(grep -o '<script' "$dom" | wc -l) == 6 ]] || fail "the page has $(grep -o '<script' "$dom" | wc -l) scripts, expected 6"
  grep -q '<h1>offrisk compare: baseline @ROWS@ &lt;img src=x onerror="document' "$dom" ||
    fail "the first label is not shown as text"
  grep -q '<td>&lt;script&gt;alert(1)&lt;/script&gt;</td>' "$dom" || fail "the second label is not shown as text"
  [[ $(grep -o '<td class="num">0.00075</td>' "$dom" | wc -l) == 2 ]] || fail "P is not 7.5e-4 per approach in both"
else
  ! grep -q 'data-pwned="' "$dom" || fail "script from a hostile name ran (data-pwned set)"
  [[ $(grep -o '<script' "$dom" | wc -l) == 6 ]] || fail "the page has $(grep -o '<script' "$dom" | wc -l) scripts, expected 6"
  grep -q '<h1>offrisk report: &lt;script&gt;alert(1)&lt;/script&gt;</h1>' "$dom" || fail "the campaign name is not shown as text"
  grep -q "<td>&lt;/script&gt;&lt;script&gt;document.documentElement.setAttribute('data-pwned','script')" "$dom" ||
    fail "the vessel name is not shown as text in the inputs table"
  grep -q "<text[^>]*>Engine (&lt;/script&gt;&lt;script&gt;document" "$dom" ||
    fail "the vessel name is not shown as text in the engine chart's title"
fi
echo "ok ($mode): $(wc -c <"$work/report.html") bytes"
