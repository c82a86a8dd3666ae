"""A COLREGS vessel in Python (docs/python.md): give way by one early 50 deg
starboard turn, stand on otherwise, back to the start heading once clear;
it reports its Rule 7 assessment of each contact (on_risk_assessment).
Run by `roadtest run --vessel "python3 starboard_vessel.py"` (session and
domain come from the environment roadtest run sets)."""
import math
import roadtest


class Starboard(roadtest.Vessel):
    def on_assignment(self, a):
        self.a, self.duty = a, {}  # contact id -> "give-way" | "stand-on" | "done"
        self.role = {}  # contact id -> the role reported: "give-way", "stand-on", "head-on"

    def on_tick(self, t):
        own, ev = t.own, self.a.evaluation
        heading = self.a.start.heading_deg
        for c in t.contacts:
            dx, dy = c.x_m - own.x_m, c.y_m - own.y_m
            vx = c.speed_mps * math.sin(math.radians(c.heading_deg)) - own.speed_mps * math.sin(math.radians(own.heading_deg))
            vy = c.speed_mps * math.cos(math.radians(c.heading_deg)) - own.speed_mps * math.cos(math.radians(own.heading_deg))
            closing = dx * vx + dy * vy < 0
            if c.id not in self.duty and closing and c.range_m <= ev.detect_m:
                # Relative bearings in [-180, 180): of the contact from us, of us from it.
                alpha = (c.true_bearing_deg - own.heading_deg + 180) % 360 - 180
                beta = (c.true_bearing_deg - c.heading_deg) % 360 - 180
                # Give way unless overtaken or crossed from port (head-on: both within 13 deg).
                head_on = max(abs(alpha), abs(beta)) < 13
                give_way = abs(alpha) <= 112.5 and (abs(beta) > 112.5 or alpha > 0 or head_on)
                self.duty[c.id] = "give-way" if give_way else "stand-on"
                self.role[c.id] = "head-on" if head_on else self.duty[c.id]
            if self.duty.get(c.id) == "give-way" and not closing and c.range_m > 2 * ev.preferred_m:
                self.duty[c.id] = "done"
            if self.duty.get(c.id) == "give-way":
                heading = self.a.start.heading_deg + 50
        return roadtest.HelmOrder(heading % 360, self.a.cruise_speed_mps or self.a.start.speed_mps)

    def on_risk_assessment(self, t):
        # Risk while a duty is open; none once done (only changes are sent).
        return [roadtest.RiskAssessment(cid, d != "done", self.role[cid] if d != "done" else "none")
                for cid, d in self.duty.items()]


if __name__ == "__main__":
    Starboard().run(roadtest.VesselIdentity(vessel_id="py-starboard", vendor="python example",
                                            length_m=5, max_speed_mps=5, max_turn_rate_dps=20))
