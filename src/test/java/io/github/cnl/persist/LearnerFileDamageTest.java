package io.github.cnl.persist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/**
 * Damage anywhere in a saved file is refused: every single-bit flip of every byte, and every
 * change of a digit to another digit, gives an {@link InvalidLearnerFileException} (not JSON, not a
 * learner file, another version, corrupted, or content that does not match the checksum), never a
 * learner that loads.
 */
class LearnerFileDamageTest {

    private static byte[] saved() throws IOException {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(2).outputs(2)
                .errorMargins(0.1, 0.3).precisionRange(0.2).neighborhoodMultiplier(2).seed(8).build());
        SeededRandom random = new SeededRandom(9);
        for (int k = 0; k < 3; k++) {
            double x = random.nextDouble();
            double y = random.nextDouble();
            learner.learn(new double[] {x, y}, new double[] {x + y, x * y});
        }
        LearnerFile.Contents contents = new LearnerFile.Contents(learner.exportState(), Map.of("task", "table"),
                Map.of(), Map.of("training", new LearnerFile.Table(List.of("x", "y"), new double[][] {{0.25, -3e-7}})));
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        LearnerFileWriter.write(contents, out);
        return out.toByteArray();
    }

    /** @return the reason the damaged file is refused, or null if it loads */
    private static Reason refusal(byte[] bytes) throws IOException {
        try {
            LearnerFile.decode(new ByteArrayInputStream(bytes), "damaged.json", 0);
            return null;
        } catch (InvalidLearnerFileException e) {
            return e.reason();
        }
    }

    @Test
    void everyBitFlipAndEveryDigitChange_isRefused() throws IOException {
        byte[] good = saved();
        assertEquals(null, refusal(good), "the undamaged file loads");
        Map<Reason, Integer> reasons = new EnumMap<>(Reason.class);
        List<String> loaded = new ArrayList<>();
        int digits = 0;
        for (int at = 0; at < good.length; at++) {
            List<byte[]> damaged = new ArrayList<>();
            for (int bit = 0; bit < 8; bit++) {
                byte[] b = good.clone();
                b[at] ^= (byte) (1 << bit);
                damaged.add(b);
            }
            if (good[at] >= '0' && good[at] <= '9') {
                digits++;
                for (char d = '0'; d <= '9'; d++) {
                    if (d != good[at]) {
                        byte[] b = good.clone();
                        b[at] = (byte) d;
                        damaged.add(b);
                    }
                }
            }
            for (byte[] b : damaged) {
                Reason r = refusal(b);
                if (r == null) {
                    loaded.add("byte " + at + " '" + (char) good[at] + "' -> '" + (char) (b[at] & 0xFF) + "'");
                } else {
                    reasons.merge(r, 1, Integer::sum);
                }
            }
        }
        assertTrue(loaded.isEmpty(), loaded.size() + " damaged files loaded, e.g. " + loaded.subList(0,
                Math.min(5, loaded.size())));
        assertTrue(digits > 300, "the file has digits to change: " + digits);
        assertTrue(reasons.getOrDefault(Reason.CHECKSUM_MISMATCH, 0) > 9 * digits / 2,
                "most digit changes are caught by the checksum: " + reasons);
    }
}
