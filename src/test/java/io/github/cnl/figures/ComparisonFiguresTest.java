package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.PngAssert;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Which figures a comparison's rows call for, and that they are written as pictures, headless. */
class ComparisonFiguresTest {

    private static final String HEADER = "method,joints,attempts,train,episode,seed,mean_error\n";

    @TempDir
    Path dir;

    /** Rows of every method at every joints, train and (for the closed loop) attempt count, two episodes each. */
    static String rows(List<String> methods, List<Integer> joints, List<Integer> trains, List<Integer> attempts) {
        StringBuilder s = new StringBuilder();
        for (String m : methods) {
            boolean executes = m.equals("closed-loop");
            for (int n : joints) {
                for (int t : trains) {
                    for (int k : executes ? attempts : List.of(0)) {
                        for (int e = 0; e < 2; e++) {
                            double error = 0.02 * n / (10.0 + n) * 1000.0 / t / (1 + 4 * k) * (1 + 0.1 * e);
                            s.append(m).append(',').append(n).append(',').append(k).append(',').append(t).append(',')
                                    .append(e).append(",7,").append(error).append('\n');
                        }
                    }
                }
            }
        }
        return s.toString();
    }

    private Path csv(String header, String rows) throws IOException {
        Files.createDirectories(dir);
        return Files.writeString(dir.resolve("compare.csv"), header + rows);
    }

    private List<String> names(String header, String rows) throws IOException {
        return ComparisonFigures.fileNames(csv(header, rows));
    }

    @Test
    void openLoopMethodsAtOneTrainCount_getTheComparisonOnly() throws IOException {
        assertEquals(List.of("compare.png"), names(HEADER,
                rows(List.of("nearest-neighbour", "jacobian"), List.of(2, 3), List.of(1000), List.of())));
    }

    @Test
    void closedLoopAtOneAttemptCount_getsNoAttemptsFigure() throws IOException {
        assertEquals(List.of("compare.png"), names(HEADER,
                rows(List.of("nearest-neighbour", "closed-loop"), List.of(2, 3), List.of(1000), List.of(3))));
    }

    @Test
    void closedLoopAtSeveralAttemptCounts_getsTheAttemptsFigure() throws IOException {
        assertEquals(List.of("compare.png", "attempts.png"), names(HEADER,
                rows(List.of("nearest-neighbour", "closed-loop"), List.of(2, 3), List.of(1000), List.of(1, 2, 3, 5))));
        assertEquals(List.of("compare.png", "attempts.png"), names(HEADER,
                rows(List.of("closed-loop"), List.of(2), List.of(1000), List.of(1, 3))), "even with no open-loop row");
    }

    @Test
    void severalTrainCounts_getTheTrainFigure() throws IOException {
        assertEquals(List.of("compare.png", "train.png"), names(HEADER,
                rows(List.of("nearest-neighbour", "jacobian"), List.of(3, 6), List.of(250, 1000, 3000), List.of())));
        assertEquals(List.of("compare.png", "attempts.png", "train.png"), names(HEADER,
                rows(List.of("jacobian", "closed-loop"), List.of(3), List.of(250, 1000), List.of(1, 3))));
    }

    @Test
    void attemptsFigure_isChosenAtTheShownTrainCount() throws IOException {
        String rows = rows(List.of("closed-loop"), List.of(2), List.of(250), List.of(1, 3))
                + rows(List.of("closed-loop"), List.of(2), List.of(1000), List.of(1));
        assertEquals(List.of("compare.png", "train.png"), names(HEADER, rows),
                "at 1000 learning situations the closed loop has one attempt count");
    }

    @Test
    void armRowsWithEmptySolveRates_keepTheirFigures_aRobotsRowsAddTheSolvedFigure() throws IOException {
        String arms = rows(List.of("nearest-neighbour", "closed-loop"), List.of(2, 3), List.of(1000), List.of(1, 3))
                .replace("\n", ",\n");
        assertEquals(List.of("compare.png", "attempts.png"), names(SolvedFigureTest.HEADER, arms));
        assertEquals(List.of("compare.png", "solved.png"), names(SolvedFigureTest.HEADER,
                SolvedFigureTest.robotRows(List.of("nearest-neighbour", "closed-loop"), List.of(1000), List.of(5))));
    }

    @Test
    void fileWithoutTrainOrAttemptsColumns_getsTheComparisonOnly() throws IOException {
        assertEquals(List.of("compare.png"), names("method,joints,episode,mean_error\n",
                "nearest-neighbour,2,0,0.015\nnearest-neighbour,3,0,0.014\nlearner-kN-best,2,0,0.012\n"));
    }

    @Test
    void writeAll_writesExactlyTheChosenFiles_asPicturesOfTheirSizes() throws IOException {
        Path csv = csv(HEADER, rows(List.of("nearest-neighbour", "learner", "jacobian", "closed-loop"),
                List.of(3, 6, 30), List.of(250, 500, 1000, 2000, 3000), List.of(1, 2, 3, 5)));
        Files.writeString(dir.resolve("plan.txt"), "# plan\nstudy=compare\ntask=planar\nexploit=200\ngoals=area\n");
        Path out = dir.resolve("figs");
        List<Path> written = ComparisonFigures.writeAll(csv, out);
        assertEquals(List.of(out.resolve("compare.png"), out.resolve("attempts.png"), out.resolve("train.png")), written);
        assertEquals("true", System.getProperty("java.awt.headless"));
        PngAssert.assertPicture(written.get(0), ComparisonFigure.WIDTH, ComparisonFigure.HEIGHT, 10);
        PngAssert.assertPicture(written.get(1), AttemptsFigure.WIDTH, AttemptsFigure.HEIGHT, 10);
        PngAssert.assertPicture(written.get(2), TrainFigure.MIN_WIDTH, TrainFigure.HEIGHT, 10);
        try (Stream<Path> files = Files.list(out)) {
            assertEquals(3, files.count(), "no temporary file left");
        }
    }

    @Test
    void writeAll_manyArms_widensTheTrainFigure() throws IOException {
        Path csv = csv(HEADER, rows(List.of("nearest-neighbour", "jacobian"), List.of(2, 3, 6, 10, 20, 30),
                List.of(250, 1000), List.of()));
        List<Path> written = ComparisonFigures.writeAll(csv, dir.resolve("figs"));
        PngAssert.assertPicture(written.get(1), 6 * TrainFigure.PANEL_WIDTH, TrainFigure.HEIGHT, 10);
    }

    @Test
    void badFiles_areRefusedNamingWhatIsWrong_beforeAnyFileIsWritten() throws IOException {
        Path out = dir.resolve("figs");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ComparisonFigures.writeAll(csv("method,joints,episode\n", "nearest-neighbour,2,0\n"), out));
        assertTrue(e.getMessage().contains("mean_error"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> ComparisonFigures.writeAll(csv(HEADER, ""), out));
        assertTrue(e.getMessage().contains("no row"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class,
                () -> ComparisonFigures.writeAll(csv(HEADER, "jacobian,3,0,many,0,7,0.01\n"), out));
        assertTrue(e.getMessage().contains("train"), e.getMessage());
        assertFalse(Files.exists(out));
        assertThrows(IllegalArgumentException.class, () -> ComparisonFigures.fileNames(dir.resolve("missing.csv")));
    }
}
