# pvpython: opens a run's snapshots.xdmf and prints the number of snapshots and the particle
# count of the last one.
import sys
from paraview.simple import XDMFReader, servermanager

reader = XDMFReader(FileNames=[sys.argv[1]])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues or [])
reader.UpdatePipeline(times[-1] if times else 0.0)
print(len(times), servermanager.Fetch(reader).GetNumberOfPoints())
