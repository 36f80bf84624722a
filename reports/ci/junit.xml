<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="ejecta validate ci" tests="124" skipped="0" failures="0" errors="0" time="373.785">
    <testsuite name="ci.invariant" tests="32" skipped="0" errors="0" failures="0">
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
        <testcase name="run.status / ci-cone90-ps2-matched [native]" classname="run.status">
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
        <testcase name="run.status / ci-cone90-ps2-matched-yade [native]" classname="run.status">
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
        <testcase name="run.fate-decided / ci-cone90-ps2-matched [native]" classname="run.fate-decided">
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
        <testcase name="run.fate-decided / ci-cone90-ps2-matched-yade [native]" classname="run.fate-decided">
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
                <property name="measured" value="0.1630 g"/>
                <property name="reference" value="≤ 2% of 59.169 g over the last 10.000 ms"/>
                <property name="tolerance" value="≤ 1.183 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.1630 g vs reference ≤ 2% of 59.169 g over the last 10.000 ms, gap +0.0000 g; tolerance ≤ 1.183 g
ejected mass between 59.169 and 59.332 g in that window</system-out>
        </testcase>
        <testcase name="ejecta.settled / ci-sphere15-ps2 [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0000 g"/>
                <property name="reference" value="≤ 2% of 60.799 g over the last 10.000 ms"/>
                <property name="tolerance" value="≤ 1.216 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.0000 g vs reference ≤ 2% of 60.799 g over the last 10.000 ms, gap +0.0000 g; tolerance ≤ 1.216 g
ejected mass between 60.799 and 60.799 g in that window</system-out>
        </testcase>
        <testcase name="ejecta.settled / ci-cone90-ps2-matched [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1630 g"/>
                <property name="reference" value="≤ 2% of 54.931 g over the last 10.000 ms"/>
                <property name="tolerance" value="≤ 1.099 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.1630 g vs reference ≤ 2% of 54.931 g over the last 10.000 ms, gap +0.0000 g; tolerance ≤ 1.099 g
ejected mass between 54.768 and 54.931 g in that window</system-out>
        </testcase>
        <testcase name="ejecta.settled / ci-cone90-ps2-matched-yade [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1630 g"/>
                <property name="reference" value="≤ 2% of 55.420 g over the last 10.000 ms"/>
                <property name="tolerance" value="≤ 1.108 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.1630 g vs reference ≤ 2% of 55.420 g over the last 10.000 ms, gap +0.0000 g; tolerance ≤ 1.108 g
ejected mass between 55.257 and 55.420 g in that window</system-out>
        </testcase>
        <testcase name="run.depth-order / ci-cone90-ps2 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 25.582 mm, max 26.060 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 25.582 mm, max 26.060 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.depth-order / ci-sphere15-ps2 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 27.003 mm, max 27.368 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 27.003 mm, max 27.368 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.depth-order / ci-cone90-ps2-matched [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 24.605 mm, max 24.930 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 24.605 mm, max 24.930 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.depth-order / ci-cone90-ps2-matched-yade [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 25.995 mm, max 26.204 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 25.995 mm, max 26.204 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="bed.core-packing / ci-cone90-ps2 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6315"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6315 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.6185</system-out>
        </testcase>
        <testcase name="bed.core-packing / ci-sphere15-ps2 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6315"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6315 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.6185</system-out>
        </testcase>
        <testcase name="bed.core-packing / ci-cone90-ps2-matched [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6315"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6315 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.6185</system-out>
        </testcase>
        <testcase name="bed.core-packing / ci-cone90-ps2-matched-yade [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6315"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6315 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.6185</system-out>
        </testcase>
        <testcase name="contact.overlap / ci-cone90-ps2 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="5.942 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m)"/>
                <property name="tolerance" value="≤ 11.235 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 5.942 % vs reference 2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m), gap +0.0000 %; tolerance ≤ 11.235 %
771 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="contact.overlap / ci-sphere15-ps2 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="6.013 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m)"/>
                <property name="tolerance" value="≤ 11.235 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 6.013 % vs reference 2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m), gap +0.0000 %; tolerance ≤ 11.235 %
1110 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="contact.overlap / ci-cone90-ps2-matched [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="4.233 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m)"/>
                <property name="tolerance" value="≤ 11.235 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 4.233 % vs reference 2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m), gap +0.0000 %; tolerance ≤ 11.235 %
463 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="contact.overlap / ci-cone90-ps2-matched-yade [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="4.209 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m)"/>
                <property name="tolerance" value="≤ 11.235 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 4.209 % vs reference 2 × v√(m/k_n)/R = 2 × 5.618 % (k_n = 1e6 N/m), gap +0.0000 %; tolerance ≤ 11.235 %
462 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="energy.budget / ci-cone90-ps2 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1078 J"/>
                <property name="reference" value="≤ 0.3782 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1078 J vs reference ≤ 0.3782 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
28.5 % of the budget</system-out>
        </testcase>
        <testcase name="energy.budget / ci-sphere15-ps2 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1156 J"/>
                <property name="reference" value="≤ 0.3800 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1156 J vs reference ≤ 0.3800 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
30.4 % of the budget</system-out>
        </testcase>
        <testcase name="energy.budget / ci-cone90-ps2-matched [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1008 J"/>
                <property name="reference" value="≤ 0.3741 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1008 J vs reference ≤ 0.3741 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
26.9 % of the budget</system-out>
        </testcase>
        <testcase name="energy.budget / ci-cone90-ps2-matched-yade [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1008 J"/>
                <property name="reference" value="≤ 0.3741 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1008 J vs reference ≤ 0.3741 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
26.9 % of the budget</system-out>
        </testcase>
        <testcase name="ejecta.accounting / ci-cone90-ps2 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="59.169 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 774.4 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 59.169 g vs reference 0.163 g ≤ m ≤ bed mass 774.4 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
        <testcase name="ejecta.accounting / ci-sphere15-ps2 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="60.799 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 774.4 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 60.799 g vs reference 0.163 g ≤ m ≤ bed mass 774.4 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
        <testcase name="ejecta.accounting / ci-cone90-ps2-matched [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="54.931 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 774.4 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 54.931 g vs reference 0.163 g ≤ m ≤ bed mass 774.4 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
        <testcase name="ejecta.accounting / ci-cone90-ps2-matched-yade [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="55.420 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 774.4 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 55.420 g vs reference 0.163 g ≤ m ≤ bed mass 774.4 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
    </testsuite>
    <testsuite name="ci.paperlab" tests="24" skipped="0" errors="0" failures="0">
        <testcase name="paper.scatter / s14.scatter-5mm.ejected-mass / ci-cone90-ps2 [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="59.169 g (n = 1)"/>
                <property name="reference" value="28.0343 ± 1.9422 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="31.134700000000578 g"/>
            </properties>
            <system-out>info: outside: measured 59.169 g (n = 1) vs reference 28.0343 ± 1.9422 g (1σ, n = 9), gap +31.1347 g; tolerance p ≥ 0.05, below α by 0.050
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; t prediction t = 15.208 (df 8.0), p = 0.000; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.scatter / s14.scatter-5mm.ejected-mass / ci-cone90-ps2-matched-yade [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="55.420 g (n = 1)"/>
                <property name="reference" value="28.0343 ± 1.9422 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="27.385700000000504 g"/>
            </properties>
            <system-out>info: outside: measured 55.420 g (n = 1) vs reference 28.0343 ± 1.9422 g (1σ, n = 9), gap +27.3857 g; tolerance p ≥ 0.05, below α by 0.050
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; t prediction t = 13.377 (df 8.0), p = 0.000; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.scatter / s14.scatter-5mm.ejected-mass / ci-cone90-ps2-matched [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="54.931 g (n = 1)"/>
                <property name="reference" value="28.0343 ± 1.9422 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="26.896700000000493 g"/>
            </properties>
            <system-out>info: outside: measured 54.931 g (n = 1) vs reference 28.0343 ± 1.9422 g (1σ, n = 9), gap +26.8967 g; tolerance p ≥ 0.05, below α by 0.050
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; t prediction t = 13.138 (df 8.0), p = 0.000; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.scatter / s14.scatter-3mm.ejected-mass / ci-cone90-ps2 [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="59.169 g (n = 1)"/>
                <property name="reference" value="29.383 ± 0.9353 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="29.78600000000058 g"/>
            </properties>
            <system-out>info: outside: measured 59.169 g (n = 1) vs reference 29.383 ± 0.9353 g (1σ, n = 9), gap +29.7860 g; tolerance p ≥ 0.05, below α by 0.050
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; t prediction t = 30.212 (df 8.0), p = 0.000; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.scatter / s14.scatter-3mm.ejected-mass / ci-cone90-ps2-matched-yade [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="55.420 g (n = 1)"/>
                <property name="reference" value="29.383 ± 0.9353 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="26.037000000000507 g"/>
            </properties>
            <system-out>info: outside: measured 55.420 g (n = 1) vs reference 29.383 ± 0.9353 g (1σ, n = 9), gap +26.0370 g; tolerance p ≥ 0.05, below α by 0.050
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; t prediction t = 26.410 (df 8.0), p = 0.000; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.scatter / s14.scatter-3mm.ejected-mass / ci-cone90-ps2-matched [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="54.931 g (n = 1)"/>
                <property name="reference" value="29.383 ± 0.9353 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="25.548000000000496 g"/>
            </properties>
            <system-out>info: outside: measured 54.931 g (n = 1) vs reference 29.383 ± 0.9353 g (1σ, n = 9), gap +25.5480 g; tolerance p ≥ 0.05, below α by 0.050
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; t prediction t = 25.914 (df 8.0), p = 0.000; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / ci-cone90-ps2 [native] (analogue)" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="59.169 g"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="29.16900000000058 g"/>
            </properties>
            <system-out>info: outside: measured 59.169 g vs reference ≈ 25–30 g, gap +29.1690 g; tolerance inside range, outside by 29.1690 g
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / ci-cone90-ps2-matched [native] (analogue)" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="54.931 g"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="24.931000000000495 g"/>
            </properties>
            <system-out>info: outside: measured 54.931 g vs reference ≈ 25–30 g, gap +24.9310 g; tolerance inside range, outside by 24.9310 g
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / ci-cone90-ps2-matched-yade [native] (analogue)" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="55.420 g"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="25.420000000000506 g"/>
            </properties>
            <system-out>info: outside: measured 55.420 g vs reference ≈ 25–30 g, gap +25.4200 g; tolerance inside range, outside by 25.4200 g
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.order.cone90-max / s14.order.5mm-eps095.cone90-ejects-most / 4 runs [native] (analogue)" classname="paper.order.cone90-max">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="cone90 59.169 g vs best other sphere15 60.799"/>
                <property name="reference" value="5-mm beads, ε_n = 0.95 (PS2, PS4, PS5): of the seven projectiles the 90° cone ejects the most, in each parameter set."/>
                <property name="tolerance" value="margin 1.9422 g"/>
                <property name="gap" value="-1.630000000000038 g"/>
            </properties>
            <system-out>info: within: measured cone90 59.169 g vs best other sphere15 60.799 vs reference 5-mm beads, ε_n = 0.95 (PS2, PS4, PS5): of the seven projectiles the 90° cone ejects the most, in each parameter set., gap -1.6300 g; tolerance margin 1.9422 g
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; lead of cone90 over the others: -1.630 g; runs: cone90 59.169, cone90 54.931, cone90 55.420, sphere15 60.799 g</system-out>
        </testcase>
        <testcase name="paper.order.experiment / s14.order.experiment.cone90-ejects-most / 4 runs [native] (analogue)" classname="paper.order.experiment">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="cone90 59.169 g vs best other sphere15 60.799"/>
                <property name="reference" value="Experiment, 5-mm beads: the 90° cone tended to eject the most (no 15-mm disk was shot into 5-mm beads). The per-shape masses are not available as numbers."/>
                <property name="tolerance" value="margin 1.9422 g"/>
                <property name="gap" value="-1.630000000000038 g"/>
            </properties>
            <system-out>info: within: measured cone90 59.169 g vs best other sphere15 60.799 vs reference Experiment, 5-mm beads: the 90° cone tended to eject the most (no 15-mm disk was shot into 5-mm beads). The per-shape masses are not available as numbers., gap -1.6300 g; tolerance margin 1.9422 g
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; lead of cone90 over the others: -1.630 g; runs: cone90 59.169, cone90 54.931, cone90 55.420, sphere15 60.799 g</system-out>
        </testcase>
        <testcase name="paper.sphere-depth / s14.penetrate.shell.final-depth / ci-sphere15-ps2 [native] (analogue)" classname="paper.sphere-depth">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="27.003 mm"/>
                <property name="reference" value="65.31 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="-38.30743333254152 mm"/>
            </properties>
            <system-out>info: outside: measured 27.003 mm vs reference 65.31 mm, gap -38.3074 mm; tolerance ±2.5 mm, outside by 35.8074 mm
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / ci-cone90-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.0015104166667216923 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.62, gap -0.0015; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / ci-sphere15-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.0015104166667216923 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.62, gap -0.0015; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / ci-cone90-ps2-matched [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.0015104166667216923 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.62, gap -0.0015; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / ci-cone90-ps2-matched-yade [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.0015104166667216923 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.62, gap -0.0015; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / ci-cone90-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.011510416666721701 1"/>
            </properties>
            <system-out>info: outside: measured 0.6185 vs reference 0.63, gap -0.0115; tolerance ±0.01, outside by 0.0015
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / ci-sphere15-ps2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.011510416666721701 1"/>
            </properties>
            <system-out>info: outside: measured 0.6185 vs reference 0.63, gap -0.0115; tolerance ±0.01, outside by 0.0015
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / ci-cone90-ps2-matched [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.011510416666721701 1"/>
            </properties>
            <system-out>info: outside: measured 0.6185 vs reference 0.63, gap -0.0115; tolerance ±0.01, outside by 0.0015
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / ci-cone90-ps2-matched-yade [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.011510416666721701 1"/>
            </properties>
            <system-out>info: outside: measured 0.6185 vs reference 0.63, gap -0.0115; tolerance ±0.01, outside by 0.0015
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / ci-cone90-ps2 [native] (analogue)" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.02151041666672171 1"/>
            </properties>
            <system-out>info: outside: measured 0.6185 vs reference ≈ 0.64, gap -0.0215; tolerance ±0.02, outside by 0.0015
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / ci-sphere15-ps2 [native] (analogue)" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.02151041666672171 1"/>
            </properties>
            <system-out>info: outside: measured 0.6185 vs reference ≈ 0.64, gap -0.0215; tolerance ±0.02, outside by 0.0015
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / ci-cone90-ps2-matched [native] (analogue)" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.02151041666672171 1"/>
            </properties>
            <system-out>info: outside: measured 0.6185 vs reference ≈ 0.64, gap -0.0215; tolerance ±0.02, outside by 0.0015
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / ci-cone90-ps2-matched-yade [native] (analogue)" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.02151041666672171 1"/>
            </properties>
            <system-out>info: outside: measured 0.6185 vs reference ≈ 0.64, gap -0.0215; tolerance ±0.02, outside by 0.0015
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; the source gives this value only approximately</system-out>
        </testcase>
    </testsuite>
    <testsuite name="ci.cross-code" tests="68" skipped="0" errors="0" failures="0">
        <testcase name="xcode.ejected-mass / xcode.liggghts.ci-cone90-ps2.ejected_mass / ci-cone90-ps2 [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="59.169 g"/>
                <property name="reference" value="57.05 g"/>
                <property name="tolerance" value="±10%"/>
                <property name="gap" value="2.1190000000000495 g"/>
            </properties>
            <system-out>info: within: measured 59.169 g vs reference 57.05 g, gap +2.1190 g; tolerance ±10%
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.582 mm"/>
                <property name="reference" value="25.00824 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.5738631498128512 mm"/>
            </properties>
            <system-out>info: within: measured 25.582 mm vs reference 25.00824 mm, gap +0.5739 mm; tolerance ±2.5 mm
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.liggghts.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 1.038 mm at t = 0.0300 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="1.0375676920869097 mm"/>
            </properties>
            <system-out>info: within: measured largest deviation 1.038 mm at t = 0.0300 s vs reference depth_mm series, 268 points, gap +1.0376 mm; tolerance band ±2.5 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-target / xcode.liggghts.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth-target">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.582 mm"/>
                <property name="reference" value="25.00824 mm"/>
                <property name="tolerance" value="±5%"/>
                <property name="gap" value="0.5738631498128512 mm"/>
            </properties>
            <system-out>info: within: measured 25.582 mm vs reference 25.00824 mm, gap +0.5739 mm; tolerance ±5%
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series-target / xcode.liggghts.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth-series-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 1.037 mm at t = 0.0297 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±(0 mm + 3%)"/>
                <property name="gap" value="1.0366563148737171 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation 1.037 mm at t = 0.0297 s vs reference depth_mm series, 268 points, gap +1.0367 mm; tolerance band ±(0 mm + 3%), outside by 0.3260 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-cone90-ps2.penetration_depth_max / ci-cone90-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="26.060 mm"/>
                <property name="reference" value="25.23446 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.8256114428984738 mm"/>
            </properties>
            <system-out>info: within: measured 26.060 mm vs reference 25.23446 mm, gap +0.8256 mm; tolerance ±2.5 mm
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.liggghts.ci-cone90-ps2.packing_fraction / ci-cone90-ps2 [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.6184896"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.6184896, gap +0.0000; tolerance ±0.000000001
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.ejected-mass / xcode.yade.ci-cone90-ps2.ejected_mass / ci-cone90-ps2 [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="59.169 g"/>
                <property name="reference" value="59.006 g"/>
                <property name="tolerance" value="±10%"/>
                <property name="gap" value="0.1630000000000038 g"/>
            </properties>
            <system-out>info: within: measured 59.169 g vs reference 59.006 g, gap +0.1630 g; tolerance ±10%
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.yade.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.582 mm"/>
                <property name="reference" value="24.53803 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="1.0440742552906421 mm"/>
            </properties>
            <system-out>info: within: measured 25.582 mm vs reference 24.53803 mm, gap +1.0441 mm; tolerance ±2.5 mm
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.yade.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 1.749 mm at t = 0.0329 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="1.7486495572090703 mm"/>
            </properties>
            <system-out>info: within: measured largest deviation 1.749 mm at t = 0.0329 s vs reference depth_mm series, 268 points, gap +1.7486 mm; tolerance band ±2.5 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-target / xcode.yade.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth-target">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.582 mm"/>
                <property name="reference" value="24.53803 mm"/>
                <property name="tolerance" value="±5%"/>
                <property name="gap" value="1.0440742552906421 mm"/>
            </properties>
            <system-out>info: within: measured 25.582 mm vs reference 24.53803 mm, gap +1.0441 mm; tolerance ±5%
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series-target / xcode.yade.ci-cone90-ps2.penetration_depth_final / ci-cone90-ps2 [native]" classname="xcode.depth-series-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 1.749 mm at t = 0.0329 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±(0 mm + 3%)"/>
                <property name="gap" value="1.7486495572090703 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation 1.749 mm at t = 0.0329 s vs reference depth_mm series, 268 points, gap +1.7486 mm; tolerance band ±(0 mm + 3%), outside by 1.0426 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.yade.ci-cone90-ps2.penetration_depth_max / ci-cone90-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="26.060 mm"/>
                <property name="reference" value="24.63283 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="1.4272447779748596 mm"/>
            </properties>
            <system-out>info: within: measured 26.060 mm vs reference 24.63283 mm, gap +1.4272 mm; tolerance ±2.5 mm
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.yade.ci-cone90-ps2.packing_fraction / ci-cone90-ps2 [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.6184896"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.6184896, gap +0.0000; tolerance ±0.000000001
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.ejected-mass / xcode.liggghts.ci-sphere15-ps2.ejected_mass / ci-sphere15-ps2 [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="60.799 g"/>
                <property name="reference" value="57.376 g"/>
                <property name="tolerance" value="±10%"/>
                <property name="gap" value="3.423000000000073 g"/>
            </properties>
            <system-out>info: within: measured 60.799 g vs reference 57.376 g, gap +3.4230 g; tolerance ±10%
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="27.003 mm"/>
                <property name="reference" value="24.46089 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="2.541673416359565 mm"/>
            </properties>
            <system-out>info: outside: measured 27.003 mm vs reference 24.46089 mm, gap +2.5417 mm; tolerance ±2.5 mm, outside by 0.0417 mm
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.liggghts.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 2.885 mm at t = 0.0608 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="2.8846855712905644 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation 2.885 mm at t = 0.0608 s vs reference depth_mm series, 268 points, gap +2.8847 mm; tolerance band ±2.5 mm, outside by 0.3847 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-target / xcode.liggghts.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="27.003 mm"/>
                <property name="reference" value="24.46089 mm"/>
                <property name="tolerance" value="±5%"/>
                <property name="gap" value="2.541673416359565 mm"/>
            </properties>
            <system-out>info: outside: measured 27.003 mm vs reference 24.46089 mm, gap +2.5417 mm; tolerance ±5%, outside by 1.3186 mm
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series-target / xcode.liggghts.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth-series-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 2.884 mm at t = 0.0602 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±(0 mm + 3%)"/>
                <property name="gap" value="2.8841784034582147 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation 2.884 mm at t = 0.0602 s vs reference depth_mm series, 268 points, gap +2.8842 mm; tolerance band ±(0 mm + 3%), outside by 2.1549 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-sphere15-ps2.penetration_depth_max / ci-sphere15-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="27.368 mm"/>
                <property name="reference" value="24.52122 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="2.846309086348544 mm"/>
            </properties>
            <system-out>info: outside: measured 27.368 mm vs reference 24.52122 mm, gap +2.8463 mm; tolerance ±2.5 mm, outside by 0.3463 mm
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.liggghts.ci-sphere15-ps2.packing_fraction / ci-sphere15-ps2 [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.6184896"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.6184896, gap +0.0000; tolerance ±0.000000001
conventions differ (slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project; walls: native exact, liggghts facets): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.ejected-mass / xcode.yade.ci-sphere15-ps2.ejected_mass / ci-sphere15-ps2 [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="60.799 g"/>
                <property name="reference" value="57.539 g"/>
                <property name="tolerance" value="±10%"/>
                <property name="gap" value="3.260000000000069 g"/>
            </properties>
            <system-out>info: within: measured 60.799 g vs reference 57.539 g, gap +3.2600 g; tolerance ±10%
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.yade.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="27.003 mm"/>
                <property name="reference" value="23.97002 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="3.032542829655231 mm"/>
            </properties>
            <system-out>info: outside: measured 27.003 mm vs reference 23.97002 mm, gap +3.0325 mm; tolerance ±2.5 mm, outside by 0.5325 mm
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.yade.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 3.428 mm at t = 0.0635 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="3.4283415471215193 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation 3.428 mm at t = 0.0635 s vs reference depth_mm series, 268 points, gap +3.4283 mm; tolerance band ±2.5 mm, outside by 0.9283 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-target / xcode.yade.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="27.003 mm"/>
                <property name="reference" value="23.97002 mm"/>
                <property name="tolerance" value="±5%"/>
                <property name="gap" value="3.032542829655231 mm"/>
            </properties>
            <system-out>info: outside: measured 27.003 mm vs reference 23.97002 mm, gap +3.0325 mm; tolerance ±5%, outside by 1.8340 mm
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series-target / xcode.yade.ci-sphere15-ps2.penetration_depth_final / ci-sphere15-ps2 [native]" classname="xcode.depth-series-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 3.428 mm at t = 0.0635 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±(0 mm + 3%)"/>
                <property name="gap" value="3.4283415471215193 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation 3.428 mm at t = 0.0635 s vs reference depth_mm series, 268 points, gap +3.4283 mm; tolerance band ±(0 mm + 3%), outside by 2.7111 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.yade.ci-sphere15-ps2.penetration_depth_max / ci-sphere15-ps2 [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="27.368 mm"/>
                <property name="reference" value="23.97027 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="3.3972553987443312 mm"/>
            </properties>
            <system-out>info: outside: measured 27.368 mm vs reference 23.97027 mm, gap +3.3973 mm; tolerance ±2.5 mm, outside by 0.8973 mm
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.yade.ci-sphere15-ps2.packing_fraction / ci-sphere15-ps2 [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.6184896"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.6184896, gap +0.0000; tolerance ±0.000000001
conventions differ (slip rule: native pkdgrav, yade truncate; tensile clipping: native off, yade on; walls: native exact, yade facets; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.ejected-mass / xcode.liggghts.ci-cone90-ps2-matched.ejected_mass / ci-cone90-ps2-matched [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="54.931 g"/>
                <property name="reference" value="57.213 g"/>
                <property name="tolerance" value="±10%"/>
                <property name="gap" value="-2.282000000000039 g"/>
            </properties>
            <system-out>pass: measured 54.931 g vs reference 57.213 g, gap -2.2820 g; tolerance ±10%
</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-cone90-ps2-matched.penetration_depth_final / ci-cone90-ps2-matched [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="24.605 mm"/>
                <property name="reference" value="25.18898 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="-0.5841257791528989 mm"/>
            </properties>
            <system-out>pass: measured 24.605 mm vs reference 25.18898 mm, gap -0.5841 mm; tolerance ±2.5 mm
</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.liggghts.ci-cone90-ps2-matched.penetration_depth_final / ci-cone90-ps2-matched [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="largest deviation -0.7641 mm at t = 0.0356 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="-0.7640697466708737 mm"/>
            </properties>
            <system-out>pass: measured largest deviation -0.7641 mm at t = 0.0356 s vs reference depth_mm series, 268 points, gap -0.7641 mm; tolerance band ±2.5 mm
268 of 268 reference points inside the run&apos;s time span</system-out>
        </testcase>
        <testcase name="xcode.depth-target / xcode.liggghts.ci-cone90-ps2-matched.penetration_depth_final / ci-cone90-ps2-matched [native]" classname="xcode.depth-target">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="24.605 mm"/>
                <property name="reference" value="25.18898 mm"/>
                <property name="tolerance" value="±5%"/>
                <property name="gap" value="-0.5841257791528989 mm"/>
            </properties>
            <system-out>info: within: measured 24.605 mm vs reference 25.18898 mm, gap -0.5841 mm; tolerance ±5%
</system-out>
        </testcase>
        <testcase name="xcode.depth-series-target / xcode.liggghts.ci-cone90-ps2-matched.penetration_depth_final / ci-cone90-ps2-matched [native]" classname="xcode.depth-series-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation -0.7641 mm at t = 0.0356 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±(0 mm + 3%)"/>
                <property name="gap" value="-0.7640697466708737 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation -0.7641 mm at t = 0.0356 s vs reference depth_mm series, 268 points, gap -0.7641 mm; tolerance band ±(0 mm + 3%), outside by 0.0119 mm
268 of 268 reference points inside the run&apos;s time span</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-cone90-ps2-matched.penetration_depth_max / ci-cone90-ps2-matched [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="24.930 mm"/>
                <property name="reference" value="25.55723 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="-0.6270167700359579 mm"/>
            </properties>
            <system-out>pass: measured 24.930 mm vs reference 25.55723 mm, gap -0.6270 mm; tolerance ±2.5 mm
</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.liggghts.ci-cone90-ps2-matched.packing_fraction / ci-cone90-ps2-matched [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.6184896"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6185 vs reference 0.6184896, gap +0.0000; tolerance ±0.000000001
</system-out>
        </testcase>
        <testcase name="xcode.ejected-mass / xcode.yade.ci-cone90-ps2-matched.ejected_mass / ci-cone90-ps2-matched [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="54.931 g"/>
                <property name="reference" value="59.006 g"/>
                <property name="tolerance" value="±10%"/>
                <property name="gap" value="-4.075000000000081 g"/>
            </properties>
            <system-out>info: within: measured 54.931 g vs reference 59.006 g, gap -4.0750 g; tolerance ±10%
conventions differ (spring frame: native project, yade pkdgrav; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.yade.ci-cone90-ps2-matched.penetration_depth_final / ci-cone90-ps2-matched [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="24.605 mm"/>
                <property name="reference" value="24.53803 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.06682263749729955 mm"/>
            </properties>
            <system-out>info: within: measured 24.605 mm vs reference 24.53803 mm, gap +0.0668 mm; tolerance ±2.5 mm
conventions differ (spring frame: native project, yade pkdgrav; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.yade.ci-cone90-ps2-matched.penetration_depth_final / ci-cone90-ps2-matched [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 0.7555 mm at t = 0.0207 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="0.7554636662395353 mm"/>
            </properties>
            <system-out>info: within: measured largest deviation 0.7555 mm at t = 0.0207 s vs reference depth_mm series, 268 points, gap +0.7555 mm; tolerance band ±2.5 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (spring frame: native project, yade pkdgrav; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-target / xcode.yade.ci-cone90-ps2-matched.penetration_depth_final / ci-cone90-ps2-matched [native]" classname="xcode.depth-target">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="24.605 mm"/>
                <property name="reference" value="24.53803 mm"/>
                <property name="tolerance" value="±5%"/>
                <property name="gap" value="0.06682263749729955 mm"/>
            </properties>
            <system-out>info: within: measured 24.605 mm vs reference 24.53803 mm, gap +0.0668 mm; tolerance ±5%
conventions differ (spring frame: native project, yade pkdgrav; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series-target / xcode.yade.ci-cone90-ps2-matched.penetration_depth_final / ci-cone90-ps2-matched [native]" classname="xcode.depth-series-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 0.7526 mm at t = 0.0204 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±(0 mm + 3%)"/>
                <property name="gap" value="0.752620115738722 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation 0.7526 mm at t = 0.0204 s vs reference depth_mm series, 268 points, gap +0.7526 mm; tolerance band ±(0 mm + 3%), outside by 0.1417 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (spring frame: native project, yade pkdgrav; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.yade.ci-cone90-ps2-matched.penetration_depth_max / ci-cone90-ps2-matched [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="24.930 mm"/>
                <property name="reference" value="24.63283 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.2973812632508377 mm"/>
            </properties>
            <system-out>info: within: measured 24.930 mm vs reference 24.63283 mm, gap +0.2974 mm; tolerance ±2.5 mm
conventions differ (spring frame: native project, yade pkdgrav; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.yade.ci-cone90-ps2-matched.packing_fraction / ci-cone90-ps2-matched [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.6184896"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.6184896, gap +0.0000; tolerance ±0.000000001
conventions differ (spring frame: native project, yade pkdgrav; tangential stiffness: native ratio, yade yade): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.ejected-mass / xcode.liggghts.ci-cone90-ps2-matched-yade.ejected_mass / ci-cone90-ps2-matched-yade [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="55.420 g"/>
                <property name="reference" value="57.213 g"/>
                <property name="tolerance" value="±10%"/>
                <property name="gap" value="-1.7930000000000277 g"/>
            </properties>
            <system-out>info: within: measured 55.420 g vs reference 57.213 g, gap -1.7930 g; tolerance ±10%
conventions differ (spring frame: native pkdgrav, liggghts project; tangential stiffness: native yade, liggghts ratio): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-cone90-ps2-matched-yade.penetration_depth_final / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.995 mm"/>
                <property name="reference" value="25.18898 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.8062456568763281 mm"/>
            </properties>
            <system-out>info: within: measured 25.995 mm vs reference 25.18898 mm, gap +0.8062 mm; tolerance ±2.5 mm
conventions differ (spring frame: native pkdgrav, liggghts project; tangential stiffness: native yade, liggghts ratio): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.liggghts.ci-cone90-ps2-matched-yade.penetration_depth_final / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 0.8218 mm at t = 0.0665 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="0.8218255550431728 mm"/>
            </properties>
            <system-out>info: within: measured largest deviation 0.8218 mm at t = 0.0665 s vs reference depth_mm series, 268 points, gap +0.8218 mm; tolerance band ±2.5 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (spring frame: native pkdgrav, liggghts project; tangential stiffness: native yade, liggghts ratio): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-target / xcode.liggghts.ci-cone90-ps2-matched-yade.penetration_depth_final / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth-target">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.995 mm"/>
                <property name="reference" value="25.18898 mm"/>
                <property name="tolerance" value="±5%"/>
                <property name="gap" value="0.8062456568763281 mm"/>
            </properties>
            <system-out>info: within: measured 25.995 mm vs reference 25.18898 mm, gap +0.8062 mm; tolerance ±5%
conventions differ (spring frame: native pkdgrav, liggghts project; tangential stiffness: native yade, liggghts ratio): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth-series-target / xcode.liggghts.ci-cone90-ps2-matched-yade.penetration_depth_final / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth-series-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 0.8218 mm at t = 0.0665 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±(0 mm + 3%)"/>
                <property name="gap" value="0.8218255550431728 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation 0.8218 mm at t = 0.0665 s vs reference depth_mm series, 268 points, gap +0.8218 mm; tolerance band ±(0 mm + 3%), outside by 0.0627 mm
268 of 268 reference points inside the run&apos;s time span; conventions differ (spring frame: native pkdgrav, liggghts project; tangential stiffness: native yade, liggghts ratio): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.liggghts.ci-cone90-ps2-matched-yade.penetration_depth_max / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="26.204 mm"/>
                <property name="reference" value="25.55723 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="0.6463164258101308 mm"/>
            </properties>
            <system-out>info: within: measured 26.204 mm vs reference 25.55723 mm, gap +0.6463 mm; tolerance ±2.5 mm
conventions differ (spring frame: native pkdgrav, liggghts project; tangential stiffness: native yade, liggghts ratio): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.liggghts.ci-cone90-ps2-matched-yade.packing_fraction / ci-cone90-ps2-matched-yade [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.6184896"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>info: within: measured 0.6185 vs reference 0.6184896, gap +0.0000; tolerance ±0.000000001
conventions differ (spring frame: native pkdgrav, liggghts project; tangential stiffness: native yade, liggghts ratio): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.ejected-mass / xcode.yade.ci-cone90-ps2-matched-yade.ejected_mass / ci-cone90-ps2-matched-yade [native]" classname="xcode.ejected-mass">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="55.420 g"/>
                <property name="reference" value="59.006 g"/>
                <property name="tolerance" value="±10%"/>
                <property name="gap" value="-3.5860000000000696 g"/>
            </properties>
            <system-out>pass: measured 55.420 g vs reference 59.006 g, gap -3.5860 g; tolerance ±10%
</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.yade.ci-cone90-ps2-matched-yade.penetration_depth_final / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="25.995 mm"/>
                <property name="reference" value="24.53803 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="1.4571940735265265 mm"/>
            </properties>
            <system-out>pass: measured 25.995 mm vs reference 24.53803 mm, gap +1.4572 mm; tolerance ±2.5 mm
</system-out>
        </testcase>
        <testcase name="xcode.depth-series / xcode.yade.ci-cone90-ps2-matched-yade.penetration_depth_final / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth-series">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="largest deviation 1.600 mm at t = 0.0548 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±2.5 mm"/>
                <property name="gap" value="1.599871229856042 mm"/>
            </properties>
            <system-out>pass: measured largest deviation 1.600 mm at t = 0.0548 s vs reference depth_mm series, 268 points, gap +1.5999 mm; tolerance band ±2.5 mm
268 of 268 reference points inside the run&apos;s time span</system-out>
        </testcase>
        <testcase name="xcode.depth-target / xcode.yade.ci-cone90-ps2-matched-yade.penetration_depth_final / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="25.995 mm"/>
                <property name="reference" value="24.53803 mm"/>
                <property name="tolerance" value="±5%"/>
                <property name="gap" value="1.4571940735265265 mm"/>
            </properties>
            <system-out>info: outside: measured 25.995 mm vs reference 24.53803 mm, gap +1.4572 mm; tolerance ±5%, outside by 0.2303 mm
</system-out>
        </testcase>
        <testcase name="xcode.depth-series-target / xcode.yade.ci-cone90-ps2-matched-yade.penetration_depth_final / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth-series-target">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="largest deviation 1.600 mm at t = 0.0548 s"/>
                <property name="reference" value="depth_mm series, 268 points"/>
                <property name="tolerance" value="band ±(0 mm + 3%)"/>
                <property name="gap" value="1.599871229856042 mm"/>
            </properties>
            <system-out>info: outside: measured largest deviation 1.600 mm at t = 0.0548 s vs reference depth_mm series, 268 points, gap +1.5999 mm; tolerance band ±(0 mm + 3%), outside by 0.8620 mm
268 of 268 reference points inside the run&apos;s time span</system-out>
        </testcase>
        <testcase name="xcode.depth / xcode.yade.ci-cone90-ps2-matched-yade.penetration_depth_max / ci-cone90-ps2-matched-yade [native]" classname="xcode.depth">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="26.204 mm"/>
                <property name="reference" value="24.63283 mm"/>
                <property name="tolerance" value="±2.5 mm"/>
                <property name="gap" value="1.5707144590969264 mm"/>
            </properties>
            <system-out>pass: measured 26.204 mm vs reference 24.63283 mm, gap +1.5707 mm; tolerance ±2.5 mm
</system-out>
        </testcase>
        <testcase name="xcode.packing / xcode.yade.ci-cone90-ps2-matched-yade.packing_fraction / ci-cone90-ps2-matched-yade [native]" classname="xcode.packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6185"/>
                <property name="reference" value="0.6184896"/>
                <property name="tolerance" value="±0.000000001"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6185 vs reference 0.6184896, gap +0.0000; tolerance ±0.000000001
</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.liggghts.ci-cone90-ps2.realised_restitution.grain-grain [native vs liggghts]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.94990"/>
                <property name="reference" value="0.9499147"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="-0.0000192526034529239 1"/>
            </properties>
            <system-out>pass: measured 0.94990 vs reference 0.9499147, gap -0.0000; tolerance ±1%
nominal ε_n 0.95; native realises -0.011 % of it, liggghts -0.009 %</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.liggghts.ci-cone90-ps2.realised_restitution.grain-wall [native vs liggghts]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.50341"/>
                <property name="reference" value="0.4988885"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="0.004519259167625689 1"/>
            </properties>
            <system-out>pass: measured 0.50341 vs reference 0.4988885, gap +0.0045; tolerance ±1%
nominal ε_n 0.5; native realises +0.682 % of it, liggghts -0.222 %</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.liggghts.ci-cone90-ps2.realised_restitution.grain-projectile [native vs liggghts]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.50341"/>
                <property name="reference" value="0.4988885"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="0.004519259167625689 1"/>
            </properties>
            <system-out>pass: measured 0.50341 vs reference 0.4988885, gap +0.0045; tolerance ±1%
nominal ε_n 0.5; native realises +0.682 % of it, liggghts -0.222 %</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.yade.ci-cone90-ps2.realised_restitution.grain-grain [native vs yade]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.94990"/>
                <property name="reference" value="0.9501156"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="-0.00022016952331560535 1"/>
            </properties>
            <system-out>info: within: measured 0.94990 vs reference 0.9501156, gap -0.0002; tolerance ±1%
nominal ε_n 0.95; native realises -0.011 % of it, yade +0.012 %; conventions differ (tensile clipping: native off, yade on): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.yade.ci-cone90-ps2.realised_restitution.grain-wall [native vs yade]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.50341"/>
                <property name="reference" value="0.5489174"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="-0.04550961641433571 1"/>
            </properties>
            <system-out>info: outside: measured 0.50341 vs reference 0.5489174, gap -0.0455; tolerance ±1%, outside by 0.0400
nominal ε_n 0.5; native realises +0.682 % of it, yade +9.783 %; conventions differ (tensile clipping: native off, yade on): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.yade.ci-cone90-ps2.realised_restitution.grain-projectile [native vs yade]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.50341"/>
                <property name="reference" value="0.5489174"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="-0.04550961641433571 1"/>
            </properties>
            <system-out>info: outside: measured 0.50341 vs reference 0.5489174, gap -0.0455; tolerance ±1%, outside by 0.0400
nominal ε_n 0.5; native realises +0.682 % of it, yade +9.783 %; conventions differ (tensile clipping: native off, yade on): a model difference, not a code disagreement; switch the native case to the other code&apos;s convention to compare the codes</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.liggghts.ci-cone90-ps2-matched.realised_restitution.grain-grain [native vs liggghts]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.95000"/>
                <property name="reference" value="0.9501156"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="-0.00011200120847609796 1"/>
            </properties>
            <system-out>pass: measured 0.95000 vs reference 0.9501156, gap -0.0001; tolerance ±1%
nominal ε_n 0.95; native realises +0.000 % of it, liggghts +0.012 %</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.liggghts.ci-cone90-ps2-matched.realised_restitution.grain-wall [native vs liggghts]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.54988"/>
                <property name="reference" value="0.5489174"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="0.0009607317533262272 1"/>
            </properties>
            <system-out>pass: measured 0.54988 vs reference 0.5489174, gap +0.0010; tolerance ±1%
nominal ε_n 0.5; native realises +9.976 % of it, liggghts +9.783 %</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.liggghts.ci-cone90-ps2-matched.realised_restitution.grain-projectile [native vs liggghts]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.54988"/>
                <property name="reference" value="0.5489174"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="0.0009607317533262272 1"/>
            </properties>
            <system-out>pass: measured 0.54988 vs reference 0.5489174, gap +0.0010; tolerance ±1%
nominal ε_n 0.5; native realises +9.976 % of it, liggghts +9.783 %</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.yade.ci-cone90-ps2-matched.realised_restitution.grain-grain [native vs yade]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.95000"/>
                <property name="reference" value="0.9501156"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="-0.00011200120847676409 1"/>
            </properties>
            <system-out>pass: measured 0.95000 vs reference 0.9501156, gap -0.0001; tolerance ±1%
nominal ε_n 0.95; native realises +0.000 % of it, yade +0.012 %</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.yade.ci-cone90-ps2-matched.realised_restitution.grain-wall [native vs yade]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.54988"/>
                <property name="reference" value="0.5489174"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="0.0009607317533257831 1"/>
            </properties>
            <system-out>pass: measured 0.54988 vs reference 0.5489174, gap +0.0010; tolerance ±1%
nominal ε_n 0.5; native realises +9.976 % of it, yade +9.783 %</system-out>
        </testcase>
        <testcase name="xcode.restitution / xcode.yade.ci-cone90-ps2-matched.realised_restitution.grain-projectile [native vs yade]" classname="xcode.restitution">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.54988"/>
                <property name="reference" value="0.5489174"/>
                <property name="tolerance" value="±1%"/>
                <property name="gap" value="0.0009607317533257831 1"/>
            </properties>
            <system-out>pass: measured 0.54988 vs reference 0.5489174, gap +0.0010; tolerance ±1%
nominal ε_n 0.5; native realises +9.976 % of it, yade +9.783 %</system-out>
        </testcase>
    </testsuite>
</testsuites>
