package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import java.util.Collection;
import java.util.Locale;

/**
 * What the episodes of a run may need of the machine, estimated before any work, so that a run
 * the Java heap cannot hold is refused at once with its bound rather than failing mid-run with an
 * {@link OutOfMemoryError}. The estimate is an upper bound: every learning situation may become a
 * context agent, each holding the regression of its local model (d(d + 1)/2 + 8 d doubles for d =
 * perceptions + 2) for each of its learners (the sweep exploitation's {@link ExploitationMethod#learners()}:
 * one for the paper's, four with learnt Jacobians; four in a comparison), and every goal keeps a few doubles; the episodes of the run's threads run at once.
 */
public final class EpisodeBudget {

    private static final double BYTES_PER_DOUBLE = 8;
    private static final double DOUBLES_PER_GOAL = 16;
    private static final double COMPARISON_LEARNERS = 4;

    private EpisodeBudget() {
    }

    /**
     * The bytes one episode of a cell may need at most.
     *
     * @param cell a cell of an arm study (it has the joints, train and exploit axes)
     * @return the estimate, in bytes
     */
    static double bytes(Cell cell) {
        double perceptions = cell.get(ArmAxes.JOINTS) + 2.0;
        double d = perceptions + 2;
        double context = BYTES_PER_DOUBLE * (d * (d + 1) / 2 + 8 * d) * learners(cell);
        return cell.get(ArmAxes.TRAIN) * context + cell.get(ArmAxes.EXPLOIT) * DOUBLES_PER_GOAL * BYTES_PER_DOUBLE;
    }

    private static double learners(Cell cell) {
        return cell.schema().name().equals(ArmStudies.COMPARE) ? COMPARISON_LEARNERS
                : AnswerMethods.exploitationOf(cell).learners();
    }

    /**
     * Refuses a run whose episodes, as many at once as it has threads, may need more than the
     * heap this Java may use.
     *
     * @param cells the cells of the episodes to run
     * @param atOnce how many episodes run at once
     * @param maxMemory the heap this Java may use, in bytes ({@link Runtime#maxMemory()})
     * @throws IllegalArgumentException naming the options, the estimate and the bound
     */
    public static void check(Collection<Cell> cells, int atOnce, long maxMemory) {
        for (Cell cell : cells) {
            double need = bytes(cell) * Math.max(1, atOnce);
            if (need > maxMemory) {
                throw new IllegalArgumentException(String.format(Locale.ROOT, "--joints %d --train %d --exploit %d"
                        + " may need up to %s per episode (every situation a context of %d perceptions)%s, more"
                        + " than the %s this Java may use: lower them%s, or raise the heap (java -Xmx)",
                        cell.get(ArmAxes.JOINTS), cell.get(ArmAxes.TRAIN), cell.get(ArmAxes.EXPLOIT),
                        size(bytes(cell)), cell.get(ArmAxes.JOINTS) + 2, atOnce > 1 ? ", " + atOnce + " at once" : "",
                        size(maxMemory), atOnce > 1 ? " or --threads" : ""));
            }
        }
    }

    /**
     * {@link #check} against this Java's heap.
     *
     * @param cells the cells of the episodes to run
     * @param atOnce how many episodes run at once
     * @throws IllegalArgumentException naming the options, the estimate and the bound
     */
    public static void check(Collection<Cell> cells, int atOnce) {
        check(cells, atOnce, Runtime.getRuntime().maxMemory());
    }

    private static String size(double bytes) {
        return bytes >= 1e9 ? String.format(Locale.ROOT, "%.1f GB", bytes / 1e9)
                : String.format(Locale.ROOT, "%.0f MB", Math.ceil(bytes / 1e6));
    }
}
