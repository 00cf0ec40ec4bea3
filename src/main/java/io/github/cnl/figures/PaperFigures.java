package io.github.cnl.figures;

import io.github.cnl.experiment.Columns;
import io.github.cnl.experiment.CsvTable;
import java.io.IOException;
import java.lang.System.Logger.Level;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.TreeSet;

/**
 * The paper's Figures 5 to 9 (docs/SPECIFICATION.md §12) drawn from any sweep's {@code episodes.csv}: the
 * per-cell means and sample standard deviations are computed here from the episodes, so a sweep
 * with fewer cells or episodes than the paper's still gives the figures it can.
 *
 * <ul>
 *   <li>{@code fig5-error-vs-joints.png}: mean goal error against joints at k_N = 0, one series per
 *       precision range (1 % and 3 %); drawn only for a sweep with at least two arm sizes;</li>
 *   <li>{@code fig6-error-vs-neighborhood-2-3-6.png}, {@code fig7-error-vs-neighborhood-10-20-30.png}:
 *       at &rho; = 3 %, mean error against the cell's mean neighbourhood size, one series per
 *       number of joints, points in the order of k_N; Fig. 6 draws the arms of at most 6 joints,
 *       Fig. 7 the larger ones, and the file names say which (the paper's grid gives these names,
 *       a sweep of 4, 6 and 10 joints {@code fig6-error-vs-neighborhood-4-6.png} and
 *       {@code fig7-error-vs-neighborhood-10.png});</li>
 *   <li>{@code fig8-error-vs-endogenous-2-3-6.png}, {@code fig9-error-vs-endogenous-10-20-30.png}:
 *       the same against the mean number of endogenous learning situations kept.</li>
 * </ul>
 * Figures 6 to 9 have a logarithmic x axis of 1 + x, since their points span decades; their titles
 * name the arms actually drawn. Goal errors are drawn in % of the reach diameter 2L (the CSV files
 * hold fractions). Error bars are one sample standard deviation over the cell's episodes.
 */
public final class PaperFigures {

    private static final System.Logger LOG = System.getLogger(PaperFigures.class.getName());

    /** The largest arm drawn with the small arms (Figs. 6 and 8), as the paper draws 2, 3 and 6 joints. */
    static final int SMALL_ARM = 6;

    /** One figure of the paper: its file name and how to draw it. */
    record Spec(String fileName, String cells, SweepFigure figure) {
    }

    private PaperFigures() {
    }

    /**
     * Writes every paper figure whose cells the sweep has; a figure without any of its cells is
     * skipped with a logged note.
     *
     * @param sweepDir the sweep's folder, holding {@code episodes.csv}
     * @param outDir the folder for the PNG files (created if needed)
     * @return the files written, in figure order
     * @throws IllegalArgumentException if {@code episodes.csv} does not exist, is malformed or lacks
     *     a column the figures need
     * @throws IllegalStateException if JFreeChart is not on the class path (the message names the artifact)
     * @throws IOException if reading or writing fails
     */
    public static List<Path> writeAll(Path sweepDir, Path outDir) throws IOException {
        JFreeChartCheck.require();
        Objects.requireNonNull(sweepDir, "sweepDir");
        Objects.requireNonNull(outDir, "outDir");
        CsvTable episodes = CsvTable.read(sweepDir.resolve("episodes.csv"));
        List<Path> written = new ArrayList<>();
        for (Spec spec : specs(episodes)) {
            Optional<Path> png = spec.figure().write(episodes, outDir.resolve(spec.fileName()));
            if (png.isPresent()) {
                written.add(png.get());
            } else {
                LOG.log(Level.INFO, "{0} skipped: {1} has no cell with {2}",
                        spec.fileName(), episodes.name(), spec.cells());
            }
        }
        return List.copyOf(written);
    }

    /** @return the five figures of the paper's grid (arms of 2, 3 and 6 joints, and of 10, 20 and 30), in order */
    static List<Spec> specs() {
        return specs(new double[] {2, 3, 6}, new double[] {10, 20, 30});
    }

    /**
     * The figures of a sweep: Figs. 6 and 8 draw its arms of at most {@value #SMALL_ARM} joints, Figs. 7
     * and 9 the larger ones, as the paper splits 2, 3, 6 from 10, 20, 30; each file is named by the
     * arm sizes it draws, so a sweep of 4, 6 and 10 joints writes {@code fig6-error-vs-neighborhood-4-6.png}
     * and {@code fig7-error-vs-neighborhood-10.png}.
     *
     * @param episodes a sweep's rows
     * @return its five figures, in order
     */
    static List<Spec> specs(CsvTable episodes) {
        TreeSet<Double> joints = new TreeSet<>();
        if (episodes.has("joints") && episodes.has("precision")) {
            for (int row = 0; row < episodes.size(); row++) {
                if (episodes.number(row, "precision") == 0.03) {
                    joints.add(episodes.number(row, "joints"));
                }
            }
        }
        double[] small = joints.headSet((double) SMALL_ARM, true).stream().mapToDouble(Double::doubleValue).toArray();
        double[] large = joints.tailSet((double) SMALL_ARM, false).stream().mapToDouble(Double::doubleValue).toArray();
        return specs(small.length == 0 ? new double[] {2, 3, 6} : small,
                large.length == 0 ? new double[] {10, 20, 30} : large);
    }

    private static List<Spec> specs(double[] small, double[] large) {
        return List.of(
                new Spec("fig5-error-vs-joints.png", "k_N = 0 and precision 0.01 or 0.03 at two or more arm sizes",
                        SweepFigure.builder("joints", "precision")
                                .where("neighborhood", 0)
                                .where("precision", 0.01, 0.03)
                                .minimumXValues(2)
                                .dodge(0.3)
                                .title("Goal error against arm size, without cooperation (k_N = 0)")
                                .build()),
                neighborhood("fig6-error-vs-neighborhood-" + names(small) + ".png", small),
                neighborhood("fig7-error-vs-neighborhood-" + names(large) + ".png", large),
                endogenous("fig8-error-vs-endogenous-" + names(small) + ".png", small),
                endogenous("fig9-error-vs-endogenous-" + names(large) + ".png", large));
    }

    private static String names(double... joints) {
        StringBuilder s = new StringBuilder();
        for (double j : joints) {
            s.append(s.length() == 0 ? "" : "-").append(Columns.number(j));
        }
        return s.toString();
    }

    private static Spec neighborhood(String file, double... joints) {
        return new Spec(file, cells(joints), at3Percent("mean_neighborhood", joints)
                .title("Goal error against neighbourhood size, " + SweepFigure.SERIES_PLACEHOLDER)
                .build());
    }

    private static Spec endogenous(String file, double... joints) {
        return new Spec(file, cells(joints), at3Percent("endogenous_kept", joints)
                .title("Goal error against endogenous learning situations, " + SweepFigure.SERIES_PLACEHOLDER)
                .xLabel("mean endogenous learning situations kept per episode")
                .build());
    }

    private static SweepFigure.Builder at3Percent(String x, double... joints) {
        return SweepFigure.builder(x, "joints").orderBy("neighborhood").where("precision", 0.03).where("joints", joints)
                .logX();
    }

    private static String cells(double... joints) {
        return "precision 0.03 and joints in " + jointList(joints).replace(" and", ",");
    }

    private static String jointList(double... joints) {
        StringBuilder s = new StringBuilder();
        for (int i = 0; i < joints.length; i++) {
            if (i > 0) {
                s.append(i == joints.length - 1 ? " and " : ", ");
            }
            s.append(Columns.number(joints[i]));
        }
        return s.toString();
    }
}
