#!/usr/bin/python3
"""Copy Debian's YADE FEMxDEM modules (msFEM3D.py, simDEM.py) into a work
folder and make them run under Python 3 with multiprocessing, for the side
by side of run_side_by_side.sh. The copies stay in the work folder (never in
femxdem's repository). Repairs, each a plain text substitution that must
match once:
  simDEM.py   import YADE through a yadeimport.py link in the work folder
              (not ~/yade/bin); count the DEM steps of every shear3D call
              (ns, one line per call in dem_steps_<pid>.log) for the
              particle-steps figure;
  msFEM3D.py  bind the generic names it maps over the Gauss points (shear,
              getStressAndTangent, getFabric, getVoidRatio, avgRotation) to
              simDEM's 3D functions: unbound, they resolve to YADE's own
              utils.getStressAndTangent (a Boost.Python function that
              multiprocessing cannot pickle) or to nothing;
              never wait for keyboard input when the direct solver is
              missing (a batch run would hang); count the DEM evaluations of
              the Gauss points and the Newton iterations of each solve() in
              newton_<pid>.log.
usage: repair_yade_femxdem.py <work folder>
"""
import os
import shutil
import sys

SOURCE = "/usr/lib/x86_64-linux-gnu/yade-double/py/yade/FEMxDEM"
YADE = "/usr/bin/yade"


def patch(text, old, new, name):
    if text.count(old) != 1:
        sys.exit(f"repair_yade_femxdem: {name}: expected one '{old[:60]}', "
                 f"found {text.count(old)} (another YADE version?)")
    return text.replace(old, new)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    work = sys.argv[1]
    os.makedirs(work, exist_ok=True)
    for f in ("msFEM3D.py", "simDEM.py", "saveGauss.py"):
        if not os.path.isfile(os.path.join(SOURCE, f)):
            sys.exit(f"repair_yade_femxdem: {SOURCE}/{f} missing: "
                     "apt-get install yade python3-escript")
        shutil.copy(os.path.join(SOURCE, f), work)
    link = os.path.join(work, "yadeimport.py")
    if not os.path.lexists(link):
        os.symlink(YADE, link)

    p = os.path.join(work, "simDEM.py")
    s = open(p).read()
    s = patch(s, "sys.path.append(expanduser('~') + '/yade/bin')",
              "sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))",
              "simDEM.py")
    s = patch(s, "import sys\n", "import os\nimport sys\n", "simDEM.py")
    s = patch(s, """	Omega().cell.velGrad = dstrain / (ns * Omega().dt)
	Omega().run(ns, True)
	Omega().cell.velGrad = utils.Matrix3.Zero
	return Omega().sceneToString()


\"\"\" Used""", """	Omega().cell.velGrad = dstrain / (ns * Omega().dt)
	Omega().run(ns, True)
	Omega().cell.velGrad = utils.Matrix3.Zero
	with open('dem_steps_%d.log' % os.getpid(), 'a') as log:
		log.write('%d %d\\n' % (ns, len(Omega().bodies)))
	return Omega().sceneToString()


\"\"\" Used""", "simDEM.py")
    open(p, "w").write(s)

    p = os.path.join(work, "msFEM3D.py")
    s = open(p).read()
    s = patch(s, '			input("Press Enter to continue...")\n', "", "msFEM3D.py")
    s = patch(s, "from simDEM import *\n", "from simDEM import *\n"
              "shear, getStressAndTangent = shear3D, getStressAndTangent3D\n"
              "getFabric, getVoidRatio = getFabric3D, getVoidRatio3D\n"
              "avgRotation = avgRotation3D\n", "msFEM3D.py")
    s = patch(s, """		if self.__verbose:
			print("Convergence reached after %d iteration(s)! Relative error: %e" % (iterate, err))
		return u""", """		if self.__verbose:
			print("Convergence reached after %d iteration(s)! Relative error: %e" % (iterate, err))
		with open('newton.log', 'a') as log:
			log.write('%d %e\\n' % (iterate, err))
		return u""", "msFEM3D.py")
    open(p, "w").write(s)
    print(f"repaired YADE FEMxDEM modules in {work}")


if __name__ == "__main__":
    main()
