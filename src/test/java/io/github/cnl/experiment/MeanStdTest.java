package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Size;

/** {@link MeanStd}: the statistics every table and figure of the runner uses. */
class MeanStdTest {

    @Property(tries = 200, seed = "20240601")
    void statistics_meanWithinRange_stdNonNegativeAndShiftInvariant(
            @ForAll @Size(min = 1, max = 20) List<@DoubleRange(min = -1e3, max = 1e3) Double> list,
            @ForAll @DoubleRange(min = -1e3, max = 1e3) double shift) {
        double[] v = list.stream().mapToDouble(Double::doubleValue).toArray();
        double[] shifted = list.stream().mapToDouble(d -> d + shift).toArray();
        double min = list.stream().mapToDouble(Double::doubleValue).min().orElseThrow();
        double max = list.stream().mapToDouble(Double::doubleValue).max().orElseThrow();
        double mean = MeanStd.of(v).mean();
        assertTrue(mean >= min - 1e-9 && mean <= max + 1e-9, "mean within [min, max]");
        double std = MeanStd.of(v).std();
        assertTrue(std >= 0);
        assertEquals(std, MeanStd.of(shifted).std(), 1e-7);
    }
}
