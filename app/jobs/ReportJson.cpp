#include "app/jobs/ReportJson.h"
