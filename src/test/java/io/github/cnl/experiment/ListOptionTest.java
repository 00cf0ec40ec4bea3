package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmTaskKind;
import io.github.cnl.tasks.arm.GoalSampling;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class ListOptionTest {

    @Test
    void ints_commaList_keepsOrder() {
        assertEquals(List.of(2, 3, 6), ListOption.ints("--joints", "2,3,6"));
        assertEquals(List.of(6, 2), ListOption.ints("--joints", " 6 , 2 "));
    }

    @Test
    void ints_range_includesBothEnds() {
        assertEquals(List.of(0, 2, 4, 6, 8, 10, 12, 14, 16), ListOption.ints("--neighborhood", "0:16:2"));
        assertEquals(List.of(1, 2, 3), ListOption.ints("--joints", "1:3"));
        assertEquals(List.of(0, 4), ListOption.ints("--joints", "0:7:4"));
        assertEquals(List.of(5), ListOption.ints("--joints", "5:5:3"));
    }

    @Test
    void ints_rangesAndValuesMixed_dropRepeats() {
        assertEquals(List.of(2, 3, 6, 10, 20, 30), ListOption.ints("--joints", "2,3,6,10:30:10,20"));
    }

    @Test
    void doubles_decimalRange_isSteppedExactly() {
        assertEquals(List.of(0.01, 0.02, 0.03), ListOption.doubles("--precision", "0.01:0.03:0.01"));
        assertEquals(List.of(0.1, 0.2, 0.3), ListOption.doubles("--w", "0.1:0.3:0.1"));
        assertEquals(List.of(0.0, 2.0, 4.0), ListOption.doubles("--neighborhood", "0:4:2"));
    }

    @Test
    void doubles_values_parseLikeDoubleToString() {
        assertEquals(List.of(0.03, 1.0E-5, 50.0), ListOption.doubles("--x", "0.03,1e-5,50"));
    }

    @Test
    void doubles_negativeZero_isZero() {
        List<Double> values = ListOption.doubles("--neighborhood", "-0,0");
        assertEquals(1, values.size());
        assertEquals(0, Double.compare(0.0, values.get(0)));
    }

    @Test
    void enums_caseInsensitive() {
        assertEquals(List.of(GoalSampling.RADIUS, GoalSampling.AREA),
                ListOption.enums("--goals", "Radius,area,AREA", GoalSampling.class));
    }

    @ParameterizedTest
    @ValueSource(strings = {"", " ", "2,,3", "2,", ",2", "x", "2.5", "3:1", "1:3:0", "1:3:-1", "1:2:3:4", "1:x",
        "0:100000:1"})
    void ints_malformed_throwsNamingOptionAndList(String text) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ListOption.ints("--joints", text));
        assertTrue(e.getMessage().startsWith("--joints: "), e.getMessage());
        assertTrue(!e.getMessage().contains("\n"), e.getMessage());
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "0.1,,0.2", "NaN", "Infinity", "1d", "0x1p3", "1e400", "0.3:0.1:0.1", "0:1:0",
        "0:1e30:1e-30", "a:b"})
    void doubles_malformed_throwsNamingOption(String text) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ListOption.doubles("--precision", text));
        assertTrue(e.getMessage().startsWith("--precision: "), e.getMessage());
    }

    @Test
    void enums_unknown_listsTheAcceptedNames() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ListOption.enums("--goals", "area,disk", GoalSampling.class));
        assertEquals("--goals: malformed list 'area,disk': 'disk' is not one of area, radius", e.getMessage());
    }

    @Test
    void aSingleValueRefused_isNotCalledAList_andGetsTheAcceptedNames() {
        assertEquals("--task: 'spherical' is not one of planar, spatial, urdf", assertThrows(IllegalArgumentException.class,
                () -> ListOption.enums("--task", "spherical", ArmTaskKind.class)).getMessage());
        assertEquals("--joints: 'two' is not an integer", assertThrows(IllegalArgumentException.class,
                () -> ListOption.ints("--joints", "two")).getMessage());
        assertEquals("--method: bad, got 'x'", assertThrows(IllegalArgumentException.class,
                () -> ListOption.of("--method", "x", v -> {
                    throw new IllegalArgumentException("bad, got '" + v + "'");
                })).getMessage());
    }

    @Test
    void ints_emptyItem_saysWhich() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ListOption.ints("--joints", "2,,3"));
        assertEquals("--joints: malformed list '2,,3': item 2 is empty", e.getMessage());
    }
}
