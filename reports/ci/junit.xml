<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="ejecta validate ci" tests="25" skipped="1" failures="4" errors="0" time="0.017">
    <testsuite name="ci.invariant" tests="14" skipped="0" errors="0" failures="4">
        <testcase name="run.status / ci-cone90-ps2 [native]" classname="run.status">
            <properties>
                <property name="outcome" value="FAIL"/>
                <property name="gated" value="true"/>
                <property name="measured" value="Diverged (diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin)"/>
                <property name="reference" value="Ok"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <failure message="FAIL: measured Diverged (diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin) vs reference Ok; tolerance exact" type="tolerance">exact condition not met
reason: A run that diverged (NaN or an overlap beyond the engine&apos;s fatal limit) or whose engine failed has no valid metrics.
source: physics / sanity bound (reference/tolerances.toml)</failure>
            <system-out>FAIL: measured Diverged (diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin) vs reference Ok; tolerance exact
exact condition not met</system-out>
        </testcase>
        <testcase name="run.status / ci-sphere15-ps2 [native]" classname="run.status">
            <properties>
                <property name="outcome" value="FAIL"/>
                <property name="gated" value="true"/>
                <property name="measured" value="Diverged (diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin)"/>
                <property name="reference" value="Ok"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <failure message="FAIL: measured Diverged (diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin) vs reference Ok; tolerance exact" type="tolerance">exact condition not met
reason: A run that diverged (NaN or an overlap beyond the engine&apos;s fatal limit) or whose engine failed has no valid metrics.
source: physics / sanity bound (reference/tolerances.toml)</failure>
            <system-out>FAIL: measured Diverged (diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin) vs reference Ok; tolerance exact
exact condition not met</system-out>
        </testcase>
        <testcase name="run.fate-decided / ci-cone90-ps2 [native]" classname="run.fate-decided">
            <properties>
                <property name="outcome" value="FAIL"/>
                <property name="gated" value="true"/>
                <property name="measured" value="diverged at t = 0.0132 s"/>
                <property name="reference" value="fate_decided before run.max_time = 0.08 s"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <failure message="FAIL: measured diverged at t = 0.0132 s vs reference fate_decided before run.max_time = 0.08 s; tolerance exact" type="tolerance">exact condition not met
reason: The ejected mass is final only when every grain&apos;s fate is decided (S14 §3 stop rule: grains within 3 diameters of the rim at rest, higher ones on their predicted parabola). A run stopped by run.max_time reports a mass that may still change.
source: physics / sanity bound (reference/tolerances.toml)</failure>
            <system-out>FAIL: measured diverged at t = 0.0132 s vs reference fate_decided before run.max_time = 0.08 s; tolerance exact
exact condition not met</system-out>
        </testcase>
        <testcase name="run.fate-decided / ci-sphere15-ps2 [native]" classname="run.fate-decided">
            <properties>
                <property name="outcome" value="FAIL"/>
                <property name="gated" value="true"/>
                <property name="measured" value="diverged at t = 0.0227 s"/>
                <property name="reference" value="fate_decided before run.max_time = 0.08 s"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <failure message="FAIL: measured diverged at t = 0.0227 s vs reference fate_decided before run.max_time = 0.08 s; tolerance exact" type="tolerance">exact condition not met
reason: The ejected mass is final only when every grain&apos;s fate is decided (S14 §3 stop rule: grains within 3 diameters of the rim at rest, higher ones on their predicted parabola). A run stopped by run.max_time reports a mass that may still change.
source: physics / sanity bound (reference/tolerances.toml)</failure>
            <system-out>FAIL: measured diverged at t = 0.0227 s vs reference fate_decided before run.max_time = 0.08 s; tolerance exact
exact condition not met</system-out>
        </testcase>
        <testcase name="run.depth-order / ci-cone90-ps2 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 15.768 mm, max 15.768 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 15.768 mm, max 15.768 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.depth-order / ci-sphere15-ps2 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 17.841 mm, max 17.841 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 17.841 mm, max 17.841 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="bed.core-packing / ci-cone90-ps2 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6441"/>
                <property name="reference" value="0.55–0.645"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6441 vs reference 0.55–0.645, gap +0.0000; tolerance inside range
global 0.6061</system-out>
        </testcase>
        <testcase name="bed.core-packing / ci-sphere15-ps2 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6441"/>
                <property name="reference" value="0.55–0.645"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6441 vs reference 0.55–0.645, gap +0.0000; tolerance inside range
global 0.6061</system-out>
        </testcase>
        <testcase name="contact.overlap / ci-cone90-ps2 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="4.380 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m)"/>
                <property name="tolerance" value="≤ 11.235 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 4.380 % vs reference 2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m), gap +0.0000 %; tolerance ≤ 11.235 %
213 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="contact.overlap / ci-sphere15-ps2 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="6.930 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m)"/>
                <property name="tolerance" value="≤ 11.235 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 6.930 % vs reference 2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m), gap +0.0000 %; tolerance ≤ 11.235 %
517 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="energy.budget / ci-cone90-ps2 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1055 J"/>
                <property name="reference" value="≤ 0.3593 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1055 J vs reference ≤ 0.3593 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
29.4 % of the budget</system-out>
        </testcase>
        <testcase name="energy.budget / ci-sphere15-ps2 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0959 J"/>
                <property name="reference" value="≤ 0.3658 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.0959 J vs reference ≤ 0.3658 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
26.2 % of the budget</system-out>
        </testcase>
        <testcase name="ejecta.accounting / ci-cone90-ps2 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="42.217 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 758.8 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 42.217 g vs reference 0.163 g ≤ m ≤ bed mass 758.8 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
        <testcase name="ejecta.accounting / ci-sphere15-ps2 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="48.248 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 758.8 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 48.248 g vs reference 0.163 g ≤ m ≤ bed mass 758.8 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
    </testsuite>
    <testsuite name="ci.paperlab" tests="10" skipped="0" errors="0" failures="0">
        <testcase name="paper.scatter / s14.scatter-5mm.ejected-mass / ci-cone90-ps2 [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0 usable runs"/>
                <property name="reference" value="28.0343 ± 1.9422 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
            </properties>
            <system-out>info: outside: measured 0 usable runs vs reference 28.0343 ± 1.9422 g (1σ, n = 9); tolerance p ≥ 0.05
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; statistical test needs the reference&apos;s sample size n ≥ 2 and at least one run</system-out>
        </testcase>
        <testcase name="paper.scatter / s14.scatter-3mm.ejected-mass / ci-cone90-ps2 [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0 usable runs"/>
                <property name="reference" value="29.383 ± 0.9353 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
            </properties>
            <system-out>info: outside: measured 0 usable runs vs reference 29.383 ± 0.9353 g (1σ, n = 9); tolerance p ≥ 0.05
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; statistical test needs the reference&apos;s sample size n ≥ 2 and at least one run</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / ci-cone90-ps2 [native] (analogue)" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="no value (run status Diverged: diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin)"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
            </properties>
            <system-out>info: outside: measured no value (run status Diverged: diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin) vs reference ≈ 25–30 g; tolerance inside range
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.sphere-depth / s14.penetrate.shell.final-depth / ci-sphere15-ps2 [native] (analogue)" classname="paper.sphere-depth">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="no value (run status Diverged: diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin)"/>
                <property name="reference" value="65.31 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
            </properties>
            <system-out>info: outside: measured no value (run status Diverged: diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin) vs reference 65.31 mm; tolerance ±2.5 mm
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / ci-cone90-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="no value (run status Diverged: diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin)"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
            </properties>
            <system-out>info: outside: measured no value (run status Diverged: diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin) vs reference 0.62; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / ci-sphere15-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="no value (run status Diverged: diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin)"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
            </properties>
            <system-out>info: outside: measured no value (run status Diverged: diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin) vs reference 0.62; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / ci-cone90-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="no value (run status Diverged: diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin)"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
            </properties>
            <system-out>info: outside: measured no value (run status Diverged: diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin) vs reference 0.63; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / ci-sphere15-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="no value (run status Diverged: diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin)"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
            </properties>
            <system-out>info: outside: measured no value (run status Diverged: diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin) vs reference 0.63; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / ci-cone90-ps2 [native] (analogue)" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="no value (run status Diverged: diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin)"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
            </properties>
            <system-out>info: outside: measured no value (run status Diverged: diverged at step 23181 (t = 1.315070e-2 s), particle 10: non-finite velocity or spin) vs reference ≈ 0.64; tolerance ±0.02
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / ci-sphere15-ps2 [native] (analogue)" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="no value (run status Diverged: diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin)"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
            </properties>
            <system-out>info: outside: measured no value (run status Diverged: diverged at step 40024 (t = 2.270581e-2 s), particle 18: non-finite velocity or spin) vs reference ≈ 0.64; tolerance ±0.02
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
    </testsuite>
    <testsuite name="ci.cross-code" tests="1" skipped="1" errors="0" failures="0">
        <testcase name="no cross-code values recorded" classname="xcode">
            <skipped/>
        </testcase>
    </testsuite>
</testsuites>
