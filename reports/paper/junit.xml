<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="ejecta validate s14-scatter-5mm + s14-projectiles-5mm-ps2 + s14-table2" tests="63" skipped="1" failures="1" errors="0" time="0.035">
    <testsuite name="s14-scatter-5mm + s14-projectiles-5mm-ps2 + s14-table2.invariant" tests="40" skipped="0" errors="0" failures="0">
        <testcase name="run.status / s14-scatter-5mm-p1 [native]" classname="run.status">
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
        <testcase name="run.status / s14-scatter-5mm-p2 [native]" classname="run.status">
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
        <testcase name="run.status / s14-scatter-5mm-p3 [native]" classname="run.status">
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
        <testcase name="run.status / s14-scatter-5mm-p4 [native]" classname="run.status">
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
        <testcase name="run.status / s14-scatter-5mm-p0 [native]" classname="run.status">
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
        <testcase name="run.fate-decided / s14-scatter-5mm-p1 [native]" classname="run.fate-decided">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="fate_decided at t = 0.6301 s"/>
                <property name="reference" value="fate_decided before run.max_time = 1 s"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>info: within: measured fate_decided at t = 0.6301 s vs reference fate_decided before run.max_time = 1 s; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.fate-decided / s14-scatter-5mm-p2 [native]" classname="run.fate-decided">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="fate_decided at t = 0.6101 s"/>
                <property name="reference" value="fate_decided before run.max_time = 1 s"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>info: within: measured fate_decided at t = 0.6101 s vs reference fate_decided before run.max_time = 1 s; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.fate-decided / s14-scatter-5mm-p3 [native]" classname="run.fate-decided">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="fate_decided at t = 0.5800 s"/>
                <property name="reference" value="fate_decided before run.max_time = 1 s"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>info: within: measured fate_decided at t = 0.5800 s vs reference fate_decided before run.max_time = 1 s; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.fate-decided / s14-scatter-5mm-p4 [native]" classname="run.fate-decided">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="fate_decided at t = 0.6401 s"/>
                <property name="reference" value="fate_decided before run.max_time = 1 s"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>info: within: measured fate_decided at t = 0.6401 s vs reference fate_decided before run.max_time = 1 s; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.fate-decided / s14-scatter-5mm-p0 [native]" classname="run.fate-decided">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="fate_decided at t = 0.7601 s"/>
                <property name="reference" value="fate_decided before run.max_time = 1 s"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>info: within: measured fate_decided at t = 0.7601 s vs reference fate_decided before run.max_time = 1 s; tolerance exact
</system-out>
        </testcase>
        <testcase name="ejecta.settled / s14-scatter-5mm-p1 [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0000 g"/>
                <property name="reference" value="≤ 2% of 33.252 g over the last 78.757 ms"/>
                <property name="tolerance" value="≤ 0.6650 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.0000 g vs reference ≤ 2% of 33.252 g over the last 78.757 ms, gap +0.0000 g; tolerance ≤ 0.6650 g
ejected mass between 33.252 and 33.252 g in that window</system-out>
        </testcase>
        <testcase name="ejecta.settled / s14-scatter-5mm-p2 [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0000 g"/>
                <property name="reference" value="≤ 2% of 31.948 g over the last 76.256 ms"/>
                <property name="tolerance" value="≤ 0.6390 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.0000 g vs reference ≤ 2% of 31.948 g over the last 76.256 ms, gap +0.0000 g; tolerance ≤ 0.6390 g
ejected mass between 31.948 and 31.948 g in that window</system-out>
        </testcase>
        <testcase name="ejecta.settled / s14-scatter-5mm-p3 [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0000 g"/>
                <property name="reference" value="≤ 2% of 29.014 g over the last 72.506 ms"/>
                <property name="tolerance" value="≤ 0.5803 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.0000 g vs reference ≤ 2% of 29.014 g over the last 72.506 ms, gap +0.0000 g; tolerance ≤ 0.5803 g
ejected mass between 29.014 and 29.014 g in that window</system-out>
        </testcase>
        <testcase name="ejecta.settled / s14-scatter-5mm-p4 [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0000 g"/>
                <property name="reference" value="≤ 2% of 32.274 g over the last 80.007 ms"/>
                <property name="tolerance" value="≤ 0.6455 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.0000 g vs reference ≤ 2% of 32.274 g over the last 80.007 ms, gap +0.0000 g; tolerance ≤ 0.6455 g
ejected mass between 32.274 and 32.274 g in that window</system-out>
        </testcase>
        <testcase name="ejecta.settled / s14-scatter-5mm-p0 [native]" classname="ejecta.settled">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0000 g"/>
                <property name="reference" value="≤ 2% of 30.807 g over the last 95.008 ms"/>
                <property name="tolerance" value="≤ 0.6161 g"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 0.0000 g vs reference ≤ 2% of 30.807 g over the last 95.008 ms, gap +0.0000 g; tolerance ≤ 0.6161 g
ejected mass between 30.807 and 30.807 g in that window</system-out>
        </testcase>
        <testcase name="run.depth-order / s14-scatter-5mm-p1 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 33.031 mm, max 34.375 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 33.031 mm, max 34.375 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.depth-order / s14-scatter-5mm-p2 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 31.045 mm, max 33.163 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 31.045 mm, max 33.163 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.depth-order / s14-scatter-5mm-p3 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 35.517 mm, max 37.159 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 35.517 mm, max 37.159 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.depth-order / s14-scatter-5mm-p4 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 31.165 mm, max 32.573 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 31.165 mm, max 32.573 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="run.depth-order / s14-scatter-5mm-p0 [native]" classname="run.depth-order">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="final 30.703 mm, max 31.910 mm"/>
                <property name="reference" value="0 &lt; final ≤ max"/>
                <property name="tolerance" value="exact"/>
            </properties>
            <system-out>pass: measured final 30.703 mm, max 31.910 mm vs reference 0 &lt; final ≤ max; tolerance exact
</system-out>
        </testcase>
        <testcase name="bed.core-packing / s14-scatter-5mm-p1 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6379"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6379 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.6296</system-out>
        </testcase>
        <testcase name="bed.core-packing / s14-scatter-5mm-p2 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6379"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6379 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.6296</system-out>
        </testcase>
        <testcase name="bed.core-packing / s14-scatter-5mm-p3 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6379"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6379 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.6296</system-out>
        </testcase>
        <testcase name="bed.core-packing / s14-scatter-5mm-p4 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6379"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6379 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.6296</system-out>
        </testcase>
        <testcase name="bed.core-packing / s14-scatter-5mm-p0 [native]" classname="bed.core-packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6379"/>
                <property name="reference" value="0.55–0.66"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 1"/>
            </properties>
            <system-out>pass: measured 0.6379 vs reference 0.55–0.66, gap +0.0000; tolerance inside range
global 0.6296</system-out>
        </testcase>
        <testcase name="contact.overlap / s14-scatter-5mm-p1 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="1.106 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m)"/>
                <property name="tolerance" value="≤ 3.035 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 1.106 % vs reference 2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m), gap +0.0000 %; tolerance ≤ 3.035 %
0 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="contact.overlap / s14-scatter-5mm-p2 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="1.442 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m)"/>
                <property name="tolerance" value="≤ 3.035 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 1.442 % vs reference 2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m), gap +0.0000 %; tolerance ≤ 3.035 %
0 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="contact.overlap / s14-scatter-5mm-p3 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="2.153 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m)"/>
                <property name="tolerance" value="≤ 3.035 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 2.153 % vs reference 2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m), gap +0.0000 %; tolerance ≤ 3.035 %
0 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="contact.overlap / s14-scatter-5mm-p4 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="1.345 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m)"/>
                <property name="tolerance" value="≤ 3.035 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 1.345 % vs reference 2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m), gap +0.0000 %; tolerance ≤ 3.035 %
0 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="contact.overlap / s14-scatter-5mm-p0 [native]" classname="contact.overlap">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="1.507 %"/>
                <property name="reference" value="2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m)"/>
                <property name="tolerance" value="≤ 3.035 %"/>
                <property name="gap" value="0 %"/>
            </properties>
            <system-out>pass: measured 1.507 % vs reference 2 × v√(m/k_n)/R = 2 × 1.518 % (k_n = 1.37e7 N/m), gap +0.0000 %; tolerance ≤ 3.035 %
0 contact-steps above 3 %</system-out>
        </testcase>
        <testcase name="energy.budget / s14-scatter-5mm-p1 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1022 J"/>
                <property name="reference" value="≤ 0.3684 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1022 J vs reference ≤ 0.3684 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
27.7 % of the budget</system-out>
        </testcase>
        <testcase name="energy.budget / s14-scatter-5mm-p2 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0971 J"/>
                <property name="reference" value="≤ 0.3662 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.0971 J vs reference ≤ 0.3662 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
26.5 % of the budget</system-out>
        </testcase>
        <testcase name="energy.budget / s14-scatter-5mm-p3 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1272 J"/>
                <property name="reference" value="≤ 0.3617 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1272 J vs reference ≤ 0.3617 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
35.2 % of the budget</system-out>
        </testcase>
        <testcase name="energy.budget / s14-scatter-5mm-p4 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.0976 J"/>
                <property name="reference" value="≤ 0.3670 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.0976 J vs reference ≤ 0.3670 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
26.6 % of the budget</system-out>
        </testcase>
        <testcase name="energy.budget / s14-scatter-5mm-p0 [native]" classname="energy.budget">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.1042 J"/>
                <property name="reference" value="≤ 0.3643 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1"/>
                <property name="tolerance" value="margin 10%"/>
                <property name="gap" value="0 J"/>
            </properties>
            <system-out>pass: measured 0.1042 J vs reference ≤ 0.3643 J = (½Mv² 0.2843 J + M g d_max + m_ej g H) × 1.1, gap +0.0000 J; tolerance margin 10%
28.6 % of the budget</system-out>
        </testcase>
        <testcase name="ejecta.accounting / s14-scatter-5mm-p1 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="33.252 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 7397 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 33.252 g vs reference 0.163 g ≤ m ≤ bed mass 7397 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
        <testcase name="ejecta.accounting / s14-scatter-5mm-p2 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="31.948 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 7397 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 31.948 g vs reference 0.163 g ≤ m ≤ bed mass 7397 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
        <testcase name="ejecta.accounting / s14-scatter-5mm-p3 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="29.014 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 7397 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 29.014 g vs reference 0.163 g ≤ m ≤ bed mass 7397 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
        <testcase name="ejecta.accounting / s14-scatter-5mm-p4 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="32.274 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 7397 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 32.274 g vs reference 0.163 g ≤ m ≤ bed mass 7397 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
        <testcase name="ejecta.accounting / s14-scatter-5mm-p0 [native]" classname="ejecta.accounting">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="30.807 g"/>
                <property name="reference" value="0.163 g ≤ m ≤ bed mass 7397 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>pass: measured 30.807 g vs reference 0.163 g ≤ m ≤ bed mass 7397 g, gap +0.0000 g; tolerance inside range
</system-out>
        </testcase>
    </testsuite>
    <testsuite name="s14-scatter-5mm + s14-projectiles-5mm-ps2 + s14-table2.paperlab" tests="22" skipped="0" errors="0" failures="1">
        <testcase name="paper.scatter / s14.scatter-5mm.ejected-mass / 5 runs [native]" classname="paper.scatter">
            <properties>
                <property name="outcome" value="FAIL"/>
                <property name="gated" value="true"/>
                <property name="measured" value="31.459 ± 1.622 g (1σ, n = 5)"/>
                <property name="reference" value="28.0343 ± 1.9422 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="3.4247000000000085 g"/>
            </properties>
            <failure message="FAIL: measured 31.459 ± 1.622 g (1σ, n = 5) vs reference 28.0343 ± 1.9422 g (1σ, n = 9), gap +3.4247 g; tolerance p ≥ 0.05, below α by 0.044" type="tolerance">Welch t = 3.523 (df 9.8), p = 0.006; F-test F = s²/σ² = 0.697 (df 4, 8), p = 0.770; α = 0.05
reason: The paper gives mean ± 1σ over 9 impact points, so the runs of the same set-up are tested as a sample: Welch&apos;s t-test on the mean and the F-test on the spread (one run: t prediction test), failing below the conventional 5 % level.
source: S14 §4 (Numerical simulations and results), text: primary impact point plus 8 points on a 2-mm circle</failure>
            <system-out>FAIL: measured 31.459 ± 1.622 g (1σ, n = 5) vs reference 28.0343 ± 1.9422 g (1σ, n = 9), gap +3.4247 g; tolerance p ≥ 0.05, below α by 0.044
Welch t = 3.523 (df 9.8), p = 0.006; F-test F = s²/σ² = 0.697 (df 4, 8), p = 0.770; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.scatter / s14.scatter-3mm.ejected-mass / 5 runs [native] (analogue)" classname="paper.scatter">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="31.459 ± 1.622 g (1σ, n = 5)"/>
                <property name="reference" value="29.383 ± 0.9353 g (1σ, n = 9)"/>
                <property name="tolerance" value="p ≥ 0.05"/>
                <property name="gap" value="2.076000000000011 g"/>
            </properties>
            <system-out>info: outside: measured 31.459 ± 1.622 g (1σ, n = 5) vs reference 29.383 ± 0.9353 g (1σ, n = 9), gap +2.0760 g; tolerance p ≥ 0.05, below α by 0.008
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational; Welch t = 2.630 (df 5.5), p = 0.042; F-test F = s²/σ² = 3.007 (df 4, 8), p = 0.173; α = 0.05</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / s14-scatter-5mm-p1 [native]" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="33.252 g"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="3.252000000000038 g"/>
            </properties>
            <system-out>info: outside: measured 33.252 g vs reference ≈ 25–30 g, gap +3.2520 g; tolerance inside range, outside by 3.2520 g
the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / s14-scatter-5mm-p2 [native]" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="31.948 g"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="1.948000000000011 g"/>
            </properties>
            <system-out>info: outside: measured 31.948 g vs reference ≈ 25–30 g, gap +1.9480 g; tolerance inside range, outside by 1.9480 g
the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / s14-scatter-5mm-p3 [native]" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="29.014 g"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0 g"/>
            </properties>
            <system-out>info: within: measured 29.014 g vs reference ≈ 25–30 g, gap +0.0000 g; tolerance inside range
the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / s14-scatter-5mm-p4 [native]" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="32.274 g"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="2.274000000000015 g"/>
            </properties>
            <system-out>info: outside: measured 32.274 g vs reference ≈ 25–30 g, gap +2.2740 g; tolerance inside range, outside by 2.2740 g
the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.cone90-range / s14.cone90.ejected-mass-range / s14-scatter-5mm-p0 [native]" classname="paper.cone90-range">
            <properties>
                <property name="outcome" value="info: outside"/>
                <property name="gated" value="false"/>
                <property name="measured" value="30.807 g"/>
                <property name="reference" value="≈ 25–30 g"/>
                <property name="tolerance" value="inside range"/>
                <property name="gap" value="0.806999999999995 g"/>
            </properties>
            <system-out>info: outside: measured 30.807 g vs reference ≈ 25–30 g, gap +0.8070 g; tolerance inside range, outside by 0.8070 g
the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / s14-scatter-5mm-p1 [native]" classname="paper.packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="0.009583333333227029 1"/>
            </properties>
            <system-out>pass: measured 0.6296 vs reference 0.62, gap +0.0096; tolerance ±0.01
</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / s14-scatter-5mm-p2 [native]" classname="paper.packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="0.009583333333227029 1"/>
            </properties>
            <system-out>pass: measured 0.6296 vs reference 0.62, gap +0.0096; tolerance ±0.01
</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / s14-scatter-5mm-p3 [native]" classname="paper.packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="0.009583333333227029 1"/>
            </properties>
            <system-out>pass: measured 0.6296 vs reference 0.62, gap +0.0096; tolerance ±0.01
</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / s14-scatter-5mm-p4 [native]" classname="paper.packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="0.009583333333227029 1"/>
            </properties>
            <system-out>pass: measured 0.6296 vs reference 0.62, gap +0.0096; tolerance ±0.01
</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.5mm / s14-scatter-5mm-p0 [native]" classname="paper.packing">
            <properties>
                <property name="outcome" value="pass"/>
                <property name="gated" value="true"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.62"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="0.009583333333227029 1"/>
            </properties>
            <system-out>pass: measured 0.6296 vs reference 0.62, gap +0.0096; tolerance ±0.01
</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / s14-scatter-5mm-p1 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.00041666666677298014 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference 0.63, gap -0.0004; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / s14-scatter-5mm-p2 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.00041666666677298014 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference 0.63, gap -0.0004; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / s14-scatter-5mm-p3 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.00041666666677298014 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference 0.63, gap -0.0004; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / s14-scatter-5mm-p4 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.00041666666677298014 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference 0.63, gap -0.0004; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing / s14.packing.3mm / s14-scatter-5mm-p0 [native] (analogue)" classname="paper.packing">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="0.63"/>
                <property name="tolerance" value="±0.01"/>
                <property name="gap" value="-0.00041666666677298014 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference 0.63, gap -0.0004; tolerance ±0.01
analogue: the run matches the reference&apos;s physics set-up but not its scale (bed or k_n), so the comparison is informational</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / s14-scatter-5mm-p1 [native]" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.010416666666772989 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference ≈ 0.64, gap -0.0104; tolerance ±0.02
the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / s14-scatter-5mm-p2 [native]" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.010416666666772989 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference ≈ 0.64, gap -0.0104; tolerance ±0.02
the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / s14-scatter-5mm-p3 [native]" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.010416666666772989 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference ≈ 0.64, gap -0.0104; tolerance ±0.02
the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / s14-scatter-5mm-p4 [native]" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.010416666666772989 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference ≈ 0.64, gap -0.0104; tolerance ±0.02
the source gives this value only approximately</system-out>
        </testcase>
        <testcase name="paper.packing-lab / s14.packing.lab / s14-scatter-5mm-p0 [native]" classname="paper.packing-lab">
            <properties>
                <property name="outcome" value="info: within"/>
                <property name="gated" value="false"/>
                <property name="measured" value="0.6296"/>
                <property name="reference" value="≈ 0.64"/>
                <property name="tolerance" value="±0.02"/>
                <property name="gap" value="-0.010416666666772989 1"/>
            </properties>
            <system-out>info: within: measured 0.6296 vs reference ≈ 0.64, gap -0.0104; tolerance ±0.02
the source gives this value only approximately</system-out>
        </testcase>
    </testsuite>
    <testsuite name="s14-scatter-5mm + s14-projectiles-5mm-ps2 + s14-table2.cross-code" tests="1" skipped="1" errors="0" failures="0">
        <testcase name="no cross-code values recorded" classname="xcode">
            <skipped/>
        </testcase>
    </testsuite>
</testsuites>
