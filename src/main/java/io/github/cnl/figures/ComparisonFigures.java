package io.github.cnl.figures;

import io.github.cnl.experiment.CsvTable;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * Every figure of a comparison's {@code compare.csv}, chosen by what its rows hold:
 *
 * <ul>
 *   <li>{@code compare.png} ({@link ComparisonFigure}), always: the error against joints per
 *       method, at one learning-situation count when the rows hold several;</li>
 *   <li>{@code attempts.png} ({@link AttemptsFigure}), when the rows at that count hold the
 *       closed loop at two or more attempt counts: the error against attempts per arm;</li>
 *   <li>{@code train.png} ({@link TrainFigure}), when the rows hold two or more
 *       learning-situation counts: the error against learning situations per method and arm;</li>
 *   <li>{@code solved.png} ({@link SolvedFigure}), when the rows hold a measured share of goals
 *       solved within 1 mm (a robot's chain: the arms in length units leave {@code solved_1mm}
 *       empty): that share against attempts, one closed-loop line per learning-situation count.</li>
 * </ul>
 * The subtitles name the task and the goals when a {@code plan.txt} lies beside the CSV file.
 */
public final class ComparisonFigures {

    /** The figure drawn from every comparison. */
    public static final String COMPARE_FILE = "compare.png";
    /** The figure of the error against attempts. */
    public static final String ATTEMPTS_FILE = AttemptsFigure.FILE;
    /** The figure of the error against learning situations. */
    public static final String TRAIN_FILE = TrainFigure.FILE;
    /** The figure of the share of goals solved within 1 mm against attempts (a robot's chain). */
    public static final String SOLVED_FILE = SolvedFigure.FILE;

    private ComparisonFigures() {
    }

    /**
     * {@return the names of the figures its rows call for, in the order {@link #writeAll} writes them}
     *
     * @param compareCsv a comparison's rows file
     * @throws IllegalArgumentException if the file does not exist, has no row, lacks a column or
     *     holds a field that is not a number where one is needed (or a {@code solved_1mm} outside
     *     [0, 1])
     * @throws IOException if reading fails
     */
    public static List<String> fileNames(Path compareCsv) throws IOException {
        Objects.requireNonNull(compareCsv, "compareCsv");
        return fileNames(ComparisonRow.read(CsvTable.read(compareCsv)));
    }

    /**
     * {@return the names of the figures they call for}
     *
     * @param rows a comparison's rows, at least one
     */
    static List<String> fileNames(List<ComparisonRow> rows) {
        List<String> names = new ArrayList<>(List.of(COMPARE_FILE));
        if (AttemptsFigure.applies(ComparisonRow.at(rows, ComparisonRow.shownTrain(rows)))) {
            names.add(ATTEMPTS_FILE);
        }
        if (TrainFigure.applies(rows)) {
            names.add(TRAIN_FILE);
        }
        if (SolvedFigure.applies(rows)) {
            names.add(SOLVED_FILE);
        }
        return List.copyOf(names);
    }

    /**
     * Reads {@code compare.csv} and writes the figures its rows call for ({@link #fileNames}),
     * replacing files of the same names; works headless.
     *
     * @param compareCsv the comparison's rows file (columns in any order)
     * @param outDir the folder of the PNG files (created if needed)
     * @return the files written, in order
     * @throws IllegalStateException if JFreeChart is not on the class path (the message names the artifact)
     * @throws IllegalArgumentException if the file does not exist, has no row, lacks a column or
     *     holds a field that is not a number where one is needed (or a {@code solved_1mm} outside
     *     [0, 1])
     * @throws IOException if reading or writing fails
     */
    public static List<Path> writeAll(Path compareCsv, Path outDir) throws IOException {
        JFreeChartCheck.require();
        Objects.requireNonNull(compareCsv, "compareCsv");
        Objects.requireNonNull(outDir, "outDir");
        List<ComparisonRow> rows = ComparisonRow.read(CsvTable.read(compareCsv));
        ComparisonProtocol protocol = ComparisonProtocol.beside(compareCsv);
        List<Path> written = new ArrayList<>();
        for (String name : fileNames(rows)) {
            Path png = outDir.resolve(name);
            written.add(switch (name) {
                case COMPARE_FILE -> PngFiles.save(ComparisonFigure.chart(rows, protocol), ComparisonFigure.WIDTH,
                        ComparisonFigure.HEIGHT, png);
                case ATTEMPTS_FILE -> PngFiles.save(AttemptsFigure.chart(rows, protocol), AttemptsFigure.WIDTH,
                        AttemptsFigure.HEIGHT, png);
                case TRAIN_FILE -> PngFiles.save(TrainFigure.chart(rows, protocol), TrainFigure.width(rows),
                        TrainFigure.HEIGHT, png);
                default -> PngFiles.save(SolvedFigure.chart(rows, protocol), SolvedFigure.WIDTH, SolvedFigure.HEIGHT,
                        png);
            });
        }
        return List.copyOf(written);
    }
}
