package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class GoalErrorTest {

    @Test
    void normalized_isTheDistanceOverTheDiameter() {
        ReachableZone zone = PlanarArm.equalSegments(3, 50).reachableZone();
        assertEquals(0.05, GoalError.normalized(new Point2(1, 1), new Point2(4, 5), zone), 1e-15);
    }

    @Test
    void normalized_goalReached_isZero() {
        ReachableZone zone = new ReachableZone(0, 2);
        assertEquals(0, GoalError.normalized(new Point2(1, 1), new Point2(1, 1), zone));
    }

    @Test
    void normalized_oppositeEndsOfTheDisk_isOne() {
        ReachableZone zone = new ReachableZone(0, 50);
        assertEquals(1, GoalError.normalized(new Point2(-50, 0), new Point2(50, 0), zone), 1e-15);
    }

    @Test
    void normalized_nullArgument_throwsNamingIt() {
        ReachableZone zone = new ReachableZone(0, 2);
        assertEquals("goal", assertThrows(NullPointerException.class,
                () -> GoalError.normalized(null, Point2.ORIGIN, zone)).getMessage());
        assertEquals("zone", assertThrows(NullPointerException.class,
                () -> GoalError.normalized(Point2.ORIGIN, Point2.ORIGIN, null)).getMessage());
    }
}
