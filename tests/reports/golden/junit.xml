<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="roadtest session-1" tests="28" failures="4" errors="2" skipped="8">
  <testsuite name="scenarios" tests="17" failures="2" errors="1" skipped="0">
    <testcase classname="roadtest.scenarios" name="head-on-1">
      <system-out>own vs tgt head-on: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="head-on-2">
      <failure message="V: scenario head-on-2: own vs tgt (head-on) compliance 40.0 % &lt; 70 %" type="FAIL">V: scenario head-on-2: own vs tgt (head-on) compliance 40.0 % &lt; 70 %</failure>
      <system-out>own vs tgt head-on: r_cpa 1000 m, safety 90.0 %, compliance 40.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="head-on-3">
      <system-out>own vs tgt head-on: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="overtaking-1">
      <system-out>own vs tgt overtaking: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="overtaking-2">
      <system-out>own vs tgt overtaking: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="overtaking-3">
      <system-out>own vs tgt overtaking: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="overtaken-1">
      <system-out>own vs tgt overtaken: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="overtaken-2">
      <system-out>own vs tgt overtaken: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="overtaken-3">
      <system-out>own vs tgt overtaken: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="crossing-give-way-1">
      <system-out>own vs tgt crossing-give-way: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="crossing-give-way-2">
      <system-out>own vs tgt crossing-give-way: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="crossing-give-way-3">
      <system-out>own vs tgt crossing-give-way: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="crossing-stand-on-1">
      <system-out>own vs tgt crossing-stand-on: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="crossing-stand-on-2">
      <system-out>own vs tgt crossing-stand-on: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="crossing-stand-on-3">
      <system-out>own vs tgt crossing-stand-on: r_cpa 1000 m, safety 90.0 %, compliance 90.0 %</system-out>
    </testcase>
    <testcase classname="roadtest.scenarios" name="unresponsive, one">
      <error message="INCONCLUSIVE: vessel unresponsive" type="INCONCLUSIVE"/>
    </testcase>
    <testcase classname="roadtest.scenarios" name="crash, starboard">
      <failure message="V: collisions: 1 &gt; 0 allowed (r_cpa &lt; R_col 50 m)" type="FAIL">V: collisions: 1 &gt; 0 allowed (r_cpa &lt; R_col 50 m)</failure>
      <system-out>own vs tgt head-on: r_cpa 12 m, safety 0.0 %, compliance 95.0 %
role check: intended crossing-stand-on, evaluated head-on</system-out>
    </testcase>
  </testsuite>
  <testsuite name="categories" tests="11" failures="2" errors="1" skipped="8">
    <testcase classname="roadtest.categories" name="I General rules (Rules 1-3)">
      <skipped message="not evaluated by profile certification" type="NOT EVALUATED"/>
    </testcase>
    <testcase classname="roadtest.categories" name="II General conduct of vessels (Rules 4-8)">
      <error message="scenario unresponsive, one INCONCLUSIVE: vessel unresponsive" type="INCONCLUSIVE">scenario unresponsive, one INCONCLUSIVE: vessel unresponsive</error>
      <system-out>PASS: mean conduct 90.3 % &gt;= 80 %
PASS: lowest encounter conduct 90.0 % &gt;= 70 %
PASS: mean Rule 7 assessment 90.3 % &gt;= 80 %
PASS: lowest encounter Rule 7 assessment 90.0 % &gt;= 70 %
INCONCLUSIVE: scenario unresponsive, one INCONCLUSIVE: vessel unresponsive
note: scenario crash, starboard: intended crossing-stand-on, evaluated head-on</system-out>
    </testcase>
    <testcase classname="roadtest.categories" name="III Special traffic schemes (Rules 9-10)">
      <skipped message="not evaluated by profile certification" type="NOT EVALUATED"/>
    </testcase>
    <testcase classname="roadtest.categories" name="IV Sailing in sight of another sailing vessel (Rule 12)">
      <skipped message="not evaluated by profile certification" type="NOT EVALUATED"/>
    </testcase>
    <testcase classname="roadtest.categories" name="V Vessel encounters in sight of one another (Rules 13-17)">
      <failure message="scenario head-on-2: own vs tgt (head-on) compliance 40.0 % &lt; 70 %" type="FAIL">scenario head-on-2: own vs tgt (head-on) compliance 40.0 % &lt; 70 %
collisions: 1 &gt; 0 allowed (r_cpa &lt; R_col 50 m)
scenario unresponsive, one INCONCLUSIVE: vessel unresponsive</failure>
      <system-out>PASS: mean compliance 87.2 % &gt;= 80 %
FAIL: scenario head-on-2: own vs tgt (head-on) compliance 40.0 % &lt; 70 %
PASS: mean safety 84.4 % &gt;= 80 %
PASS: near misses: 0 &lt;= 0 allowed (R_col 50 m &lt;= r_cpa &lt; R_nm 185 m)
FAIL: collisions: 1 &gt; 0 allowed (r_cpa &lt; R_col 50 m)
PASS: coverage: head-on 4 encounters &gt;= 3 required
PASS: coverage: overtaking 3 encounters &gt;= 3 required
PASS: coverage: overtaken 3 encounters &gt;= 3 required
PASS: coverage: crossing-give-way 3 encounters &gt;= 3 required
PASS: coverage: crossing-stand-on 3 encounters &gt;= 3 required
INCONCLUSIVE: scenario unresponsive, one INCONCLUSIVE: vessel unresponsive
note: scenario crash, starboard: intended crossing-stand-on, evaluated head-on</system-out>
    </testcase>
    <testcase classname="roadtest.categories" name="VI Responsibilities in sight of one another (Rules 11, 18)">
      <skipped message="not exercised: no encounter of the vessel under test with a vessel other than power-driven (Rule 18) in this run" type="NOT EVALUATED"/>
    </testcase>
    <testcase classname="roadtest.categories" name="VII Restricted visibility (Rule 19)">
      <skipped message="not exercised: no encounter of the vessel under test with a vessel not in sight (Rule 19) in this run" type="NOT EVALUATED"/>
    </testcase>
    <testcase classname="roadtest.categories" name="VIII Lights and shapes (Rules 20-31)">
      <skipped message="not evaluated by profile certification" type="NOT EVALUATED"/>
    </testcase>
    <testcase classname="roadtest.categories" name="IX Sound and light signals (Rules 32-37)">
      <skipped message="not evaluated by profile certification" type="NOT EVALUATED"/>
    </testcase>
    <testcase classname="roadtest.categories" name="X Inter-vehicle communications">
      <skipped message="not evaluated by profile certification" type="NOT EVALUATED"/>
    </testcase>
    <testcase classname="roadtest.categories" name="XI Cumulative performance including local customs">
      <failure message="category V FAIL" type="FAIL">category V FAIL
category II INCONCLUSIVE
scenario unresponsive, one INCONCLUSIVE: vessel unresponsive</failure>
      <system-out>INCONCLUSIVE: category II INCONCLUSIVE
FAIL: category V FAIL
NOT EVALUATED: category VI NOT EVALUATED
NOT EVALUATED: category VII NOT EVALUATED
INCONCLUSIVE: scenario unresponsive, one INCONCLUSIVE: vessel unresponsive
PASS: the road test ran with DDS Security
PASS: signed with the certifier&#39;s key
note: local customs are not assessed by this suite</system-out>
    </testcase>
  </testsuite>
</testsuites>
