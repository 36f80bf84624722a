<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="ejecta validate ci" tests="38" skipped="0" failures="0" errors="0" time="162.520">
    <testsuite name="ci.invariant" tests="16" skipped="0" errors="0" failures="0">
        <testcase name="run.status / ci-cone90-ps2 [native]" classname="run.status">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="Ok"/>
                <property name="reference" value="Ok"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured Ok vs reference Ok; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.status / ci-sphere15-ps2 [native]" classname="run.status">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="Ok"/>
                <property name="reference" value="Ok"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured Ok vs reference Ok; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.fate-decided / ci-cone90-ps2 [native]" classname="run.fate-decided">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="max_time at t = 0.0800 s"/>
                <property name="reference" value="fate_decided before run.max_time = 0.08 s"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>info: outside: measured max_time at t = 0.0800 s vs reference fate_decided before run.max_time = 0.08 s; tolerance exact
exact condition not met</system-out>
        </testcase>
        <testcase name="run.fate-decided / ci-sphere15-ps2 [native]" classname="run.fate-decided">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="max_time at t = 0.0800 s"/>
                <property name="reference" value="fate_decided before run.max_time = 0.08 s"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>info: outside: measured max_time at t = 0.0800 s vs reference fate_decided before run.max_time = 0.08 s; tolerance exact
exact condition not met</system-out>
        </testcase>
        <testcase name="ejecta.settled / ci-cone90-ps2 [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.3260 g"/>
                <property name="reference" value="≤ 2% of 56.561 g over the last 10.000 ms"/>
                <property name="tolerance" value="≤ 1.131 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.3260 g vs reference ≤ 2% of 56.561 g over the last 10.000 ms, gap +0.0000 g; tolerance ≤ 1.131 g
ejected mass between 56.235 and 56.561 g in that window</system-out>
        </testcase>
        <testcase name="ejecta.settled / ci-sphere15-ps2 [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0000 g"/>
                <property name="reference" value="≤ 2% of 56.072 g over the last 10.000 ms"/>
                <property name="tolerance" value="≤ 1.121 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.0000 g vs reference ≤ 2% of 56.072 g over the last 10.000 ms, gap +0.0000 g; tolerance ≤ 1.121 g
ejected mass between 56.072 and 56.072 g in that window</system-out>
        </testcase>
        <testcase name="run.depth-order / ci-cone90-ps2 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 26.954 mm, max 26.969 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 26.954 mm, max 26.969 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.depth-order / ci-sphere15-ps2 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 25.412 mm, max 25.600 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 25.412 mm, max 25.600 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="bed.core-packing / ci-cone90-ps2 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6430"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6430 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.5996</system-out>
        </testcase>
        <testcase name="bed.core-packing / ci-sphere15-ps2 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6430"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6430 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.5996</system-out>
        </testcase>
        <testcase name="contact.overlap / ci-cone90-ps2 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="4.506 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m)"/>
                <property name="tolerance" value="≤ 11.235 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 4.506 % vs reference 2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m), gap +0.0000 %; tolerance ≤ 11.235 %
304 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="contact.overlap / ci-sphere15-ps2 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="6.816 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m)"/>
                <property name="tolerance" value="≤ 11.235 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 6.816 % vs reference 2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m), gap +0.0000 %; tolerance ≤ 11.235 %
413 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="energy.budget / ci-cone90-ps2 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1060 J"/>
                <property name="reference" value="≤ 0.3756 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1060 J vs reference ≤ 0.3756 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
28.2 % of the budget</system-out>
        </testcase>
        <testcase name="energy.budget / ci-sphere15-ps2 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1025 J"/>
                <property name="reference" value="≤ 0.3746 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1025 J vs reference ≤ 0.3746 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
27.4 % of the budget</system-out>
        </testcase>
        <testcase name="ejecta.accounting / ci-cone90-ps2 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="56.561 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 750.6 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 56.561 g vs reference 0.163 g ≤ m ≤ bed mass 750.6 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
        <testcase name="ejecta.accounting / ci-sphere15-ps2 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="56.072 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 750.6 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 56.072 g vs reference 0.163 g ≤ m ≤ bed mass 750.6 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
    </testsuite>
    <testsuite name="ci.paperlab" tests="12" skipped="0" errors="0" failures="0">
        <testcase name="paper.scatter / s14.scatter-5mm.ejected-mass / ci-cone90-ps2 [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="56.561 g (n = 1)"/>
                <property name="reference" value="28.0343 ± 1.9422 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="28.526700000000524 g"/>
            </properties>
            <system-out>info: outside: measured 56.561 g (n = 1) vs reference 28.0343 ± 1.9422 g (1σ, n = 9), gap +28.5267 g; tolerance p ≥ 0.05, below α by 0.050
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; t prediction t = 13.934 (df 8.0), p = 0.000; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.scatter / s14.scatter-3mm.ejected-mass / ci-cone90-ps2 [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="56.561 g (n = 1)"/>
                <property name="reference" value="29.383 ± 0.9353 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="27.178000000000527 g"/>
            </properties>
            <system-out>info: outside: measured 56.561 g (n = 1) vs reference 29.383 ± 0.9353 g (1σ, n = 9), gap +27.1780 g; tolerance p ≥ 0.05, below α by 0.050
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; t prediction t = 27.567 (df 8.0), p = 0.000; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / ci-cone90-ps2 [native] (analogue)" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="56.561 g"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="26.561000000000526 g"/>
            </properties>
            <system-out>info: outside: measured 56.561 g vs reference ≈ 25–30 g, gap +26.5610 g; tolerance inside range, outside by 26.5610 g
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.order.cone90-max / s14.order.5mm-eps095.cone90-ejects-most / 2 runs [native] (analogue)" classname="paper.order.cone90-max">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="cone90 56.561 g vs best other sphere15 56.072"/>
                <property name="reference" value="5-mm beads, ε_n = 0.95 (PS2, PS4, PS5): of the seven projectiles the 90° cone ejects the most, in each parameter set."/>
                <property name="tolerance" value="margin 1.9422 g"/>
                <property name="gap" value="0.4890000000000114 g"/>
            </properties>
            <system-out>info: within: measured cone90 56.561 g vs best other sphere15 56.072 vs reference 5-mm beads, ε_n = 0.95 (PS2, PS4, PS5): of the seven projectiles the 90° cone ejects the most, in each parameter set., gap +0.4890 g; tolerance margin 1.9422 g
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; lead of cone90 over the others: 0.4890 g; runs: cone90 56.561, sphere15 56.072 g</system-out>
        </testcase>
        <testcase name="paper.order.experiment / s14.order.experiment.cone90-ejects-most / 2 runs [native] (analogue)" classname="paper.order.experiment">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="cone90 56.561 g vs best other sphere15 56.072"/>
                <property name="reference" value="Experiment, 5-mm beads: the 90° cone tended to eject the most (no 15-mm disk was shot into 5-mm beads). The per-shape masses are not available as numbers."/>
                <property name="tolerance" value="margin 1.9422 g"/>
                <property name="gap" value="0.4890000000000114 g"/>
            </properties>
            <system-out>info: within: measured cone90 56.561 g vs best other sphere15 56.072 vs reference Experiment, 5-mm beads: the 90° cone tended to eject the most (no 15-mm disk was shot into 5-mm beads). The per-shape masses are not available as numbers., gap +0.4890 g; tolerance margin 1.9422 g
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; lead of cone90 over the others: 0.4890 g; runs: cone90 56.561, sphere15 56.072 g</system-out>
        </testcase>
        <testcase name="paper.sphere-depth / s14.penetrate.shell.final-depth / ci-sphere15-ps2 [native] (analogue)" classname="paper.sphere-depth">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.412 mm"/>
                <property name="reference" value="65.31 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="-39.897957357535354 mm"/>
            </properties>
            <system-out>info: outside: measured 25.412 mm vs reference 65.31 mm, gap -39.8980 mm; tolerance ±2.5 mm, outside by 37.3980 mm
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / ci-cone90-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.5996"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.020390625000052065 1"/>
            </properties>
            <system-out>info: outside: measured 0.5996 vs reference 0.62, gap -0.0204; tolerance ±0.01, outside by 0.0104
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / ci-sphere15-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.5996"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.020390625000052065 1"/>
            </properties>
            <system-out>info: outside: measured 0.5996 vs reference 0.62, gap -0.0204; tolerance ±0.01, outside by 0.0104
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / ci-cone90-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.5996"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.030390625000052074 1"/>
            </properties>
            <system-out>info: outside: measured 0.5996 vs reference 0.63, gap -0.0304; tolerance ±0.01, outside by 0.0204
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / ci-sphere15-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.5996"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.030390625000052074 1"/>
            </properties>
            <system-out>info: outside: measured 0.5996 vs reference 0.63, gap -0.0304; tolerance ±0.01, outside by 0.0204
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / ci-cone90-ps2 [native] (analogue)" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.5996"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.04039062500005208 1"/>
            </properties>
            <system-out>info: outside: measured 0.5996 vs reference ≈ 0.64, gap -0.0404; tolerance ±0.02, outside by 0.0204
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / ci-sphere15-ps2 [native] (analogue)" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.5996"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.04039062500005208 1"/>
            </properties>
            <system-out>info: outside: measured 0.5996 vs reference ≈ 0.64, gap -0.0404; tolerance ±0.02, outside by 0.0204
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
    </testsuite>
    <testsuite name="ci.cross-code" tests="10" skipped="0" errors="0" failures="0">
        <testcase name="xcode.ejected-mass / xcode.liggghts.ci-cone90-ps2.ejected_mass / ci-cone90-ps2 [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="56.561 g"/>
                <property name="reference" value="52.812 g"/>
                <property name="tolerance" value="±20%"/>
                <property name="gap" value="3.7490000000000805 g"/>
            </properties>
            <system-out>info: within: measured 56.561 g vs reference 52.812 g, gap +3.7490 g; tolerance ±20%
recorded on another bed file than this run&apos;s</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="26.954 mm"/>
                <property name="reference" value="26.58363 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.36992310167119413 mm"/>
            </properties>
            <system-out>info: within: measured 26.954 mm vs reference 26.58363 mm, gap +0.3699 mm; tolerance ±2.5 mm
recorded on another bed file than this run&apos;s</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.liggghts.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="largest deviation 1.193 mm at t = 0.0021 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="1.1925460096899538 mm"/>
            </properties>
            <system-out>pass: measured largest deviation 1.193 mm at t = 0.0021 s vs reference depth_mm series, 268 points, gap +1.1925 mm; tolerance band ±2.5 mm
268 of 268 reference points inside the run&apos;s time span</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-cone90-ps2.penetration_depth_max / ci-cone90-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="26.969 mm"/>
                <property name="reference" value="26.79593 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.17299295154670702 mm"/>
            </properties>
            <system-out>info: within: measured 26.969 mm vs reference 26.79593 mm, gap +0.1730 mm; tolerance ±2.5 mm
recorded on another bed file than this run&apos;s</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.liggghts.ci-cone90-ps2.packing_fraction / ci-cone90-ps2 [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.5996"/>
                <property name="reference" value="0.6061198"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="-0.0065104166666656305 1"/>
            </properties>
            <system-out>info: outside: measured 0.5996 vs reference 0.6061198, gap -0.0065; tolerance ±0.000000001, outside by 0.0065
recorded on another bed file than this run&apos;s</system-out>
        </testcase>
        <testcase name="xcode.ejected-mass / xcode.liggghts.ci-sphere15-ps2.ejected_mass / ci-sphere15-ps2 [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="56.072 g"/>
                <property name="reference" value="48.737 g"/>
                <property name="tolerance" value="±20%"/>
                <property name="gap" value="7.335000000000143 g"/>
            </properties>
            <system-out>info: within: measured 56.072 g vs reference 48.737 g, gap +7.3350 g; tolerance ±20%
recorded on another bed file than this run&apos;s</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.412 mm"/>
                <property name="reference" value="24.98135 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.4306896028905989 mm"/>
            </properties>
            <system-out>info: within: measured 25.412 mm vs reference 24.98135 mm, gap +0.4307 mm; tolerance ±2.5 mm
recorded on another bed file than this run&apos;s</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.liggghts.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="largest deviation 0.9727 mm at t = 0.0015 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="0.9726906478448498 mm"/>
            </properties>
            <system-out>pass: measured largest deviation 0.9727 mm at t = 0.0015 s vs reference depth_mm series, 268 points, gap +0.9727 mm; tolerance band ±2.5 mm
268 of 268 reference points inside the run&apos;s time span</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-sphere15-ps2.penetration_depth_max / ci-sphere15-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.600 mm"/>
                <property name="reference" value="25.4681 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.13179680686271666 mm"/>
            </properties>
            <system-out>info: within: measured 25.600 mm vs reference 25.4681 mm, gap +0.1318 mm; tolerance ±2.5 mm
recorded on another bed file than this run&apos;s</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.liggghts.ci-sphere15-ps2.packing_fraction / ci-sphere15-ps2 [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.5996"/>
                <property name="reference" value="0.6061198"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="-0.0065104166666656305 1"/>
            </properties>
            <system-out>info: outside: measured 0.5996 vs reference 0.6061198, gap -0.0065; tolerance ±0.000000001, outside by 0.0065
recorded on another bed file than this run&apos;s</system-out>
        </testcase>
    </testsuite>
</testsuites>
