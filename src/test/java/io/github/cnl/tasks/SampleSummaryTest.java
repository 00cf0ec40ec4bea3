package io.github.cnl.tasks;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class SampleSummaryTest {

    @Test
    void oddSample_medianIsTheMiddleValue() {
        SampleSummary s = SampleSummary.of(new double[] {5, 1, 3});
        assertEquals(3, s.mean(), 1e-15);
        assertEquals(3, s.median());
        assertEquals(2, s.std(), 1e-15);
    }

    @Test
    void evenSample_medianIsTheMeanOfTheMiddleValues() {
        SampleSummary s = SampleSummary.of(new double[] {4, 1, 2, 10});
        assertEquals(4.25, s.mean(), 1e-15);
        assertEquals(3, s.median());
        // squares of deviations: 0.0625 + 10.5625 + 5.0625 + 33.0625 = 48.75, over n - 1 = 3
        assertEquals(Math.sqrt(16.25), s.std(), 1e-14);
    }

    @Test
    void singleValue_hasZeroStd() {
        SampleSummary s = SampleSummary.of(new double[] {0.7});
        assertEquals(new SampleSummary(0.7, 0.7, 0, 0.7), s);
    }

    @Test
    void of_doesNotReorderItsInput() {
        double[] values = {3, 1, 2};
        SampleSummary.of(values);
        assertEquals(3, values[0]);
    }

    @Test
    void emptySample_throws() {
        assertEquals("values must hold >= 1 value, got 0",
                assertThrows(IllegalArgumentException.class, () -> SampleSummary.of(new double[0])).getMessage());
    }

    @Test
    void p95_interpolatesAtRankNineteenTwentiethsOfTheLast() {
        double[] values = new double[21];
        for (int i = 0; i < values.length; i++) {
            values[20 - i] = i;
        }
        assertEquals(19.0, SampleSummary.of(values).p95(), 1e-12);
        assertEquals(1.9, SampleSummary.of(new double[] {0, 1, 2}).p95(), 1e-12);
    }

    @Test
    void p95_isNeverBelowTheMedian() {
        SampleSummary s = SampleSummary.of(new double[] {5, 5, 5, 5});
        assertEquals(5, s.p95());
        assertEquals(s.median(), s.p95());
    }
}
